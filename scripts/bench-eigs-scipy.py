#!/usr/bin/python3
"""The scipy side of scripts/bench-eigs: the same shift-invert solve as ssq-eigs.

usage: bench-eigs-scipy.py L.mtx M.mtx K SIGMA|smallest TOL
"smallest" uses ssq-eigs' shift for the K smallest, -1e-8 trace(L)/trace(M).
Prints one JSON object: read/solve seconds, eigenvalues (ascending), ncv.
Run with Debian's /usr/bin/python3 (python3-scipy).
"""
import json
import sys
import time

import numpy as np
import scipy
import scipy.io
import scipy.sparse.linalg


def main():
    l_path, m_path, k, tol = sys.argv[1], sys.argv[2], int(sys.argv[3]), float(sys.argv[5])
    start = time.perf_counter()
    L = scipy.io.mmread(l_path).tocsc()
    M = scipy.io.mmread(m_path).tocsc()
    read_seconds = time.perf_counter() - start
    sigma = -1e-8 * L.diagonal().sum() / M.diagonal().sum() if sys.argv[4] == "smallest" else float(sys.argv[4])
    n = L.shape[0]
    ncv = min(n, max(2 * k + 1, 20))  # scipy's default, and ssq-eigs'
    v0 = np.random.default_rng(0).uniform(-1.0, 1.0, n)  # fixed start, as ssq-eigs
    start = time.perf_counter()
    values, vectors = scipy.sparse.linalg.eigsh(L, k=k, M=M, sigma=sigma, which="LM", mode="normal",
                                                tol=tol, ncv=ncv, v0=v0)
    solve_seconds = time.perf_counter() - start
    order = np.argsort(values)
    values, vectors = values[order], vectors[:, order]
    residuals = np.linalg.norm(L @ vectors - (M @ vectors) * values, axis=0) / np.linalg.norm(vectors, axis=0)
    json.dump({"scipy": scipy.__version__, "read_seconds": read_seconds, "solve_seconds": solve_seconds,
               "ncv": ncv, "eigenvalues": values.tolist(), "max_residual": float(residuals.max())}, sys.stdout)
    print()


if __name__ == "__main__":
    main()

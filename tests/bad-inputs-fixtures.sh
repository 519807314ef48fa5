# Fixtures for tests/bad-inputs.tsv, created in the current folder.
make_bad_input_fixtures() {
  ssq-generate sphere --subdivisions 2 -o sphere.obj
  ssq-generate torus --major 12 --minor 8 -o torus.obj
  ssq-laplace sphere.obj -o sphere.L.mtx --mass sphere.M.mtx
  ssq-laplace torus.obj -o torus.L.mtx --mass torus.M.mtx
  : > empty.obj
  head -c 2048 /dev/urandom > garbage.bin
  printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nv 0 -1 1\nf 1 2 3\nf 2 1 4\nf 1 2 5\n' > nonmanifold.obj
  printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 4 3\n' > flipped.obj
  printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' > open.obj
  printf 'v 0 0 nan\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n' > nan.obj
  printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 9\nf 2 3 4\n' > range.obj
  printf 'v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n' > zeroarea.obj
  printf 'OFF\n999999999 999999999 0\n0 0 0\n' > huge.off
  printf 'ply\nformat binary_little_endian 1.0\nelement vertex 400000000\nproperty double x\nproperty double y\nproperty double z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n' > huge.ply
  head -c 300 sphere.L.mtx > truncated.mtx
  printf '%%%%MatrixMarket matrix coordinate real general\n99999999 99999999 999999999999\n1 1 1\n' > huge.mtx
  printf 'v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 2 4\n' > repeated.quad.obj
  printf 'solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 1 1 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid x\n' > quadfacet.stl
  { printf 'binary STL header'; head -c 63 /dev/zero; printf '\020\000\000\000'; head -c 100 /dev/zero; } > truncated.stl
}

# Fixtures of ssq-relax and ssq-remesh: a quasi-dual complex of the 40×40 torus and its parameterization.
make_relax_fixtures() {
  ssq-generate torus -o torus40.obj
  ssq-laplace -q torus40.obj -o torus40.L.mtx --mass torus40.M.mtx
  ssq-eigs -q torus40.L.mtx --mass torus40.M.mtx -k 20 -o torus40.eigs
  ssq-msc -q torus40.obj torus40.eigs --vector 16 -o torus40.primal.json
  ssq-dual -q torus40.obj torus40.primal.json -o torus40.dual.json
  ssq-relax -q torus40.obj torus40.dual.json --best-effort -o torus40.param.json  # any parameterization will do
}
# Run them with the others.
eval "$(declare -f make_bad_input_fixtures | sed '1s/make_bad_input_fixtures/make_core_bad_input_fixtures/')"
make_bad_input_fixtures() {
  make_core_bad_input_fixtures
  make_relax_fixtures
}

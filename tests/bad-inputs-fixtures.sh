# Fixtures for tests/bad-inputs.tsv, created in the current folder.
make_bad_input_fixtures() {
  ssq-generate sphere --subdivisions 2 -o sphere.obj
  ssq-generate torus --major 12 --minor 8 -o torus.obj
  ssq-laplace sphere.obj -o sphere.L.mtx --mass sphere.M.mtx
  ssq-laplace torus.obj -o torus.L.mtx --mass torus.M.mtx
  : > empty.obj
  head -c 2048 /dev/urandom > garbage.bin
  printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\nf 1 2 4\n' > nonmanifold.obj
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
}

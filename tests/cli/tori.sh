#!/usr/bin/env bash
# Tori of revolution through the driver, with its defaults: every vertex of
# valence 4 (a torus needs no extraordinary vertex, Fig. 12) and quads with
# right angles. Their repeated eigenvalues give complexes that are the same
# layout turned about the axis; when those copies took ssq-select's places
# to relax, a thin torus was left with sheared layouts only (angle sigma
# 41 degrees at R / r = 5, 20 degrees at R / r = 3.3). Also with noise, which
# splits each pair of eigenvalues slightly.
source "$(dirname "$0")/lib.sh"

noisy() {
  awk 'BEGIN { srand(7) }
       /^v / { printf "v %.9g %.9g %.9g\n", $2 + 0.006 * (rand() - 0.5), $3 + 0.006 * (rand() - 0.5),
               $4 + 0.006 * (rand() - 0.5); next }
       { print }' "$1"
}
for minor_radius in 0.2 0.3 0.35; do
  ssq-generate -q torus --major 60 --minor 30 --minor-radius $minor_radius -o exact.$minor_radius.obj
  noisy exact.$minor_radius.obj >noisy.$minor_radius.obj
  for shape in exact noisy; do
    mesh=$shape.$minor_radius.obj
    ssq-quadrangulate -q $mesh -o $mesh.quads.obj --keep work.$mesh 2>/dev/null ||
      fail "$mesh: ssq-quadrangulate failed"
    jq -r --arg mesh "$mesh" --slurpfile p work.$mesh/pipeline.json \
      '"\($mesh): \(.quad.quads) quads, \(.valence.extraordinary) extraordinary, angle sigma \(.angles.sigma)," +
       " vector \($p[0].winner.vector) \($p[0].winner.kind)"' work.$mesh/quality.json
    jq -e '.valid and .valence.extraordinary == 0 and .angles.sigma < 8' work.$mesh/quality.json >/dev/null ||
      fail "$mesh: $(jq -c '[.valid, .valence.extraordinary, .angles.sigma]' work.$mesh/quality.json)"
  done
done

#!/usr/bin/env python3
"""Checks of ssq-quadrangulate --align's choice in a kept work folder.

usage: align_choice.py FOLDER

With a direction, candidates are remeshed in ssq-select's ranking order
(quads.K.obj for the K-th relaxed complex of select.json) and the first
that is valid, within 2 % of the bounding-box diagonal, within +-15 % of
the face target and at most 25 degrees of angle sigma before fairing is
taken (ssq-quadrangulate(1), --align). Asserts that the faired quads are
that candidate's when there is one, and prints the choice's alignment.
"""
import json
import os
import sys


def main(folder):
    pipeline = json.load(open(os.path.join(folder, "pipeline.json")))
    target = pipeline["target_faces"]
    faired = [s for s in pipeline["stages"] if s["name"] == "fair the choice"][-1]["command"][2]
    chosen = int(os.path.basename(faired).split(".")[1])
    relaxed = [c for c in json.load(open(os.path.join(folder, "select.json")))["ranking"] if c["relaxed"]]
    first_good = None
    k = 1
    while os.path.exists(os.path.join(folder, "param.%d.json" % k)):
        quality_file = os.path.join(folder, "quality.%d.json" % k)
        if os.path.exists(quality_file):
            q = json.load(open(quality_file))
            good = (q["valid"] and q["distance"]["hausdorff_relative"] <= 0.02 and
                    abs(q["quad"]["quads"] - target) <= 0.15 * target and q["angles"]["sigma"] <= 25)
            if good and first_good is None:
                first_good = k
        k += 1
    if first_good is not None and chosen != first_good:
        sys.exit(f"candidate {chosen} taken, but {first_good} came first in the ranking and was good enough")
    winner = relaxed[chosen - 1]
    if (winner["vector"], winner["kind"]) != (pipeline["winner"]["vector"], pipeline["winner"]["kind"]):
        sys.exit(f"pipeline.json's winner {pipeline['winner']} is not candidate {chosen} of the ranking {winner}")
    print(winner["alignment"])


main(sys.argv[1])

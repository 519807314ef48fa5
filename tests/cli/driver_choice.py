#!/usr/bin/env python3
"""Checks of ssq-quadrangulate's choice among the candidates of a kept work folder.

usage: driver_choice.py FOLDER

Each candidate K of a layout left param.K.json and, if it was remeshed,
quality.K.json, in FOLDER (the first layout) or FOLDER/layout.D/. The choice
is the candidate whose quads the driver faired (the "fair the choice" stage
of pipeline.json; param.json is that candidate's parameterization, or the
second try's with stretch-minimizing charts). Asserts, for valid
candidates, what the driver's ranking promises (ssq-quadrangulate(1)):
 - none is within 2 % of the bounding-box diagonal of the input when the
   choice is not, within ±15 % of the face target when the choice is not,
   at most 25 degrees of angle sigma before fairing when the choice is not,
   or else a step of remoteness closer to the input than the choice (steps
   of a factor 2 from 0.5 %);
 - unless the choice ended the search (valid, within 0.5 %, on target, angle
   sigma at most 25 degrees before fairing: the rest of its batch ran but
   was not considered), none of the choice's own
   layout that ranks the same so far, from a bijective parameterization if
   the choice's is, has quads of a smaller angle sigma than the choice had
   before its final fairing.
A choice from a layout between two (step 6) that was judged on its finished
quads (quality.finished.json in its folder) is ranked by those.
"""
import glob
import json
import math
import os
import sys


def remoteness(quality):
    h = quality["distance"]["hausdorff_relative"]
    return 0 if h <= 0.005 else 1 + math.floor(math.log(h / 0.005) / math.log(2))


def rank(candidate):
    return (candidate["hausdorff"] > 0.02, not candidate["on_target"], candidate["angle_sigma"] > 25,
            candidate["remoteness"])


def main(folder):
    pipeline = json.load(open(os.path.join(folder, "pipeline.json")))
    target = pipeline["target_faces"]
    # The last one: a layout between two finishes its choice before it is judged.
    faired = [s for s in pipeline["stages"] if s["name"] == "fair the choice"][-1]["command"][2]
    number = os.path.basename(faired).split(".")[1]
    chosen = os.path.realpath(os.path.join(os.path.dirname(faired), "param.%s.json" % number))
    candidates = []
    for param in sorted(glob.glob(folder + "/param.[0-9]*.json") + glob.glob(folder + "/layout.*/param.[0-9]*.json")):
        quality_file = param.replace("param.", "quality.")
        if not os.path.exists(quality_file):
            continue  # not remeshed: a patch relaxed away to no triangle of its own
        p, q = json.load(open(param)), json.load(open(quality_file))
        candidates.append({
            "file": param,
            "layout": os.path.dirname(param),
            "valid": q["valid"],
            "remoteness": remoteness(q),
            "hausdorff": q["distance"]["hausdorff_relative"],
            "angle_sigma": q["angles"]["sigma"],
            "on_target": abs(q["quad"]["quads"] - target) <= 0.15 * target,
            "bijective": p["distortion"]["flipped_triangles"] == 0 and p["merged_edges"] == 0 and p["chart_defects"] == 0,
            "chosen": os.path.realpath(param) == chosen,
        })
    choice = next((c for c in candidates if c["chosen"]), None)
    if choice is None:
        sys.exit(f"the faired quads {faired} are none of the remeshed candidates'")
    judged = dict(choice)
    finished_file = os.path.join(choice["layout"], "quality.finished.json")
    if os.path.exists(finished_file):
        f = json.load(open(finished_file))
        if not (f["valid"] and f["distance"]["hausdorff_relative"] <= 0.02):
            sys.exit(f"{finished_file}: the choice's finished quads are not valid within 2 %")
        judged.update(hausdorff=f["distance"]["hausdorff_relative"], remoteness=remoteness(f),
                      on_target=abs(f["quad"]["quads"] - target) <= 0.15 * target)
    for c in candidates:
        if not c["valid"]:
            continue
        if rank(c) < rank(judged):
            sys.exit(f"{c['file']} is valid and within 2 %, on target, settled (sigma <= 25) or a step closer to the input than the choice {choice['file']}")
        final = choice["valid"] and choice["remoteness"] == 0 and choice["on_target"] and choice["angle_sigma"] <= 25
        alike = (not final and c["layout"] == choice["layout"] and rank(c) == rank(choice) and
                 (c["bijective"] or not choice["bijective"]))
        if alike and c["angle_sigma"] < choice["angle_sigma"]:
            sys.exit(f"{c['file']} is valid, ranks as high and has better angles than the choice {choice['file']}")
    print(f"choice {choice['file']}: remoteness {judged['remoteness']}, Hausdorff {judged['hausdorff']:.4f}, "
          f"angle sigma {choice['angle_sigma']:.2f}")


if __name__ == "__main__":
    main(sys.argv[1])

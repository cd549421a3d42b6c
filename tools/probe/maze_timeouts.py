#!/usr/bin/env python3
"""Where the Figure 1(b) maze's episodes fail, read from `ropras3 run` records (python3, standard
library only; not part of the build).

    python3 tools/probe/maze_timeouts.py results/a.jsonl [results/b.jsonl ...]

Per file and over all of them, by outcome: how many episodes entered the goal corridor (behind
the two-cell door from the north-east hall), how many read each landmark (the landmark is the
one holding the true position at a step whose observation carries a reading), the belief's
larger standard deviation 40 moves after first entering the north hall east of x 29 and at the
last move, where timeouts end, and how many moves each episode spent in the north-east hall.
The landmarks come from worlds/maze2d.xml; the halls are the maze script's
(tools/worlds/maze2d.py).
"""
import collections
import json
import re
import statistics
import sys
from pathlib import Path

WORLD = Path(__file__).resolve().parents[2] / "worlds" / "maze2d.xml"


def landmarks():
    xml = WORLD.read_text()
    out = {}
    for m in re.finditer(r'<site name="landmark(\d+)" type="box" pos="([^"]+)" size="([^"]+)"', xml):
        p = [float(v) for v in m.group(2).split()]
        s = [float(v) for v in m.group(3).split()]
        out[int(m.group(1))] = (p[0] - s[0], p[0] + s[0], p[1] - s[1], p[1] + s[1])
    return out


def region(x, y):
    if 40 <= x < 42 and 27 <= y < 29:
        return "the door"
    if 38 <= x < 49 and 22 <= y < 27:
        return "goal corridor"
    if x >= 40 and 29 <= y < 45:
        return "north-east hall"
    if y >= 40.5:
        return "north hall"
    return "elsewhere"


def main(files):
    marks = landmarks()
    total = collections.defaultdict(lambda: collections.defaultdict(list))
    for f in files:
        for line in open(f):
            line = line.strip()
            if not line:
                continue
            e = json.loads(line)
            if "trajectory" not in e:
                continue
            t = e["trajectory"]
            o = e["outcome"]
            pos = [s["true"]["robots"][0][:2] for s in t]
            read = set()
            for s, (x, y) in zip(t, pos):
                if s["obs"].get("reading"):
                    read.update(k for k, (a, b, c, d) in marks.items() if a < x < b and c < y < d)
            hall = next((i for i, (x, y) in enumerate(pos) if y > 40.5 and x > 29), None)
            r = total[o]
            r["episodes"].append(1)
            r["entered the goal corridor"].append(any(region(x, y) == "goal corridor" for x, y in pos))
            for k in marks:
                r[f"read landmark {k}"].append(k in read)
            r["moves in the north-east hall"].append(sum(region(x, y) == "north-east hall" for x, y in pos))
            if hall is not None:
                j = min(len(t) - 1, hall + 40)
                r["spread 40 moves into the north hall"].append(max(t[j]["belief"]["spread"][:2]))
            r["spread at the last move"].append(max(t[-1]["belief"]["spread"][:2]))
            r["ends in"].append(region(*pos[-1]))
    for o, r in sorted(total.items()):
        print(f"{o}: {len(r['episodes'])} episodes")
        for key, v in r.items():
            if key == "episodes":
                continue
            if key == "ends in":
                print(f"  ends in: {dict(collections.Counter(v))}")
            elif isinstance(v[0], bool):
                print(f"  {key}: {sum(v)}")
            else:
                print(f"  {key}: {min(v):.1f}-{max(v):.1f}, median {statistics.median(v):.1f}")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])

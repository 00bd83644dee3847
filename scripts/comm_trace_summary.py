#!/usr/bin/env python3
"""Summarises a GROVE_COMM_TRACE of a 2-rank job (PREFIX.0 and PREFIX.1, written by
engine/learn/distributed/gloo_communicator.cpp): per kind of collective, the entry skew
between the ranks (rank 1 - rank 0: imbalance) and the latency after the last rank entered
(the collective itself), and the compute between consecutive gradient all-reduces per rank.
The first two iterations (warm-up) are skipped.

usage: scripts/comm_trace_summary.py PREFIX
"""
import statistics as st
import sys


def load(path):
    return [line.split(None, 3) for line in open(path)]


def main(prefix):
    a, b = load(prefix + ".0"), load(prefix + ".1")
    if len(a) != len(b):
        sys.exit(f"the ranks' traces differ in length ({len(a)} vs {len(b)} calls)")
    rows = []
    for x, y in zip(a, b):
        if x[3].strip() != y[3].strip():
            sys.exit(f"the ranks' calls differ: {x[3].strip()} vs {y[3].strip()}")
        rows.append((x[3].strip(), int(x[0]), int(x[1]), int(y[0]), int(y[1])))
    meets = [i for i, r in enumerate(rows) if r[0] == "arrive"]
    rows = rows[meets[2]:] if len(meets) > 2 else rows
    kinds = {}
    for what, e0, x0, e1, x1 in rows:
        kinds.setdefault(what, []).append(((e1 - e0) / 1e6, (max(x0, x1) - max(e0, e1)) / 1e6,
                                           (x0 - e0) / 1e6, (x1 - e1) / 1e6))
    print(f"{'collective':32s} {'n':>4s}  {'skew med':>8s} {'|skew| mean':>11s}  {'latency med':>11s} {'mean':>6s}"
          f"  {'in call r0':>10s} {'r1':>6s}   (ms)")
    for what, v in kinds.items():
        col = lambda i: [t[i] for t in v]
        print(f"{what:32s} {len(v):4d}  {st.median(col(0)):8.3f} {st.mean(abs(s) for s in col(0)):11.3f}"
              f"  {st.median(col(1)):11.3f} {st.mean(col(1)):6.3f}  {st.mean(col(2)):10.3f} {st.mean(col(3)):6.3f}")
    g = [r for r in rows if r[0] == "gradient"]
    for rank, (enter, leave) in enumerate(((1, 2), (3, 4))):
        gaps = [(g[i + 1][enter] - g[i][leave]) / 1e6 for i in range(len(g) - 1)]
        gaps = [x for x in gaps if x < 20]  # within an update (not across the collection)
        if gaps:
            print(f"rank {rank}: compute between gradient all-reduces: median {st.median(gaps):.3f} ms, "
                  f"mean {st.mean(gaps):.3f} ms")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])

#!/usr/bin/env python3
"""Plots `lgp bench quality --json Q.json`: median depth against the number of objects, one line
per planner mode, with the bound of the pieces and the stand rate of each mode's plans.

Usage: scripts/plot_quality.py Q.json OUT.svg

Writes a plain SVG (no plotting library: Debian's python3 has none by default)."""
import json
import sys

COLOURS = {"bound": "#888888", "guided": "#1f77b4", "mcts": "#d62728", "random": "#2ca02c"}


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    try:
        with open(sys.argv[1]) as f:
            doc = json.load(f)
        if doc.get("benchmark") != "quality":
            raise ValueError("not an `lgp bench quality` document")
        rows = doc["rows"]
    except (OSError, ValueError, KeyError) as e:
        print(f"plot_quality: {sys.argv[1]}: {e}", file=sys.stderr)
        sys.exit(2)

    objects = sorted({r["objects"] for r in rows})
    modes = list(dict.fromkeys(r["mode"] for r in rows))
    series = {m: [] for m in modes}
    bound = {}
    stands = {m: [0, 0] for m in modes}
    for r in rows:
        series[r["mode"]].append((r["objects"], r["median_depth"]))
        bound[r["objects"]] = r["bound_depth"]
        for run in r["runs"]:
            if run.get("stands") is not None:
                stands[r["mode"]][0] += 1 if run["stands"] else 0
                stands[r["mode"]][1] += 1

    w, h, left, right, top, bottom = 640, 400, 60, 170, 30, 50
    xmax = max(objects)
    ymax = max(max(bound.values()), max(d for s in series.values() for _, d in s))
    ymax = (int(ymax / 10) + 1) * 10

    def px(n):
        return left + (w - left - right) * n / xmax

    def py(d):
        return h - bottom - (h - top - bottom) * d / ymax

    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" '
           f'font-family="sans-serif" font-size="12">',
           f'<rect width="{w}" height="{h}" fill="white"/>',
           f'<text x="{left}" y="18" font-size="14">Median tower depth found '
           f'(lgp bench quality, {doc.get("seeds", "?")} seeds per size)</text>']
    # axes and grid
    for d in range(0, ymax + 1, 10):
        out.append(f'<line x1="{left}" y1="{py(d):.1f}" x2="{w - right}" y2="{py(d):.1f}" '
                   f'stroke="#eeeeee"/>')
        out.append(f'<text x="{left - 8}" y="{py(d) + 4:.1f}" text-anchor="end">{d}</text>')
    for n in objects:
        out.append(f'<text x="{px(n):.1f}" y="{h - bottom + 18}" text-anchor="middle">{n}</text>')
    out.append(f'<line x1="{left}" y1="{h - bottom}" x2="{w - right}" y2="{h - bottom}" '
               f'stroke="black"/>')
    out.append(f'<line x1="{left}" y1="{top}" x2="{left}" y2="{h - bottom}" stroke="black"/>')
    out.append(f'<text x="{(left + w - right) / 2}" y="{h - 12}" text-anchor="middle">'
               f'objects</text>')
    out.append(f'<text x="16" y="{(top + h - bottom) / 2}" text-anchor="middle" '
               f'transform="rotate(-90 16 {(top + h - bottom) / 2})">depth (levels)</text>')

    def line(points, colour, dash=""):
        path = " ".join(f"{px(n):.1f},{py(d):.1f}" for n, d in points)
        extra = f' stroke-dasharray="{dash}"' if dash else ""
        out.append(f'<polyline points="{path}" fill="none" stroke="{colour}" '
                   f'stroke-width="2"{extra}/>')
        for n, d in points:
            out.append(f'<circle cx="{px(n):.1f}" cy="{py(d):.1f}" r="3" fill="{colour}"/>')

    line(sorted(bound.items()), COLOURS["bound"], "6,4")
    legend = [("bound of the pieces", COLOURS["bound"])]
    for m in modes:
        line(sorted(series[m]), COLOURS.get(m, "black"))
        ok, n = stands[m]
        legend.append((f"{m}" + (f" ({ok}/{n} stand)" if n else ""), COLOURS.get(m, "black")))
    for i, (label, colour) in enumerate(legend):
        y = top + 20 + 20 * i
        out.append(f'<line x1="{w - right + 10}" y1="{y}" x2="{w - right + 30}" y2="{y}" '
                   f'stroke="{colour}" stroke-width="2"/>')
        out.append(f'<text x="{w - right + 36}" y="{y + 4}">{label}</text>')
    out.append("</svg>")
    with open(sys.argv[2], "w") as f:
        f.write("\n".join(out) + "\n")
    print(f"wrote {sys.argv[2]}")


if __name__ == "__main__":
    main()

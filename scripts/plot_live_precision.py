#!/usr/bin/env python3
"""Plot the live calibration's predicted precision against frames (docs/live-calibration.md).

Reads the reports of `uscal record --live-calibrate ... --report R.json` (their "live" history,
docs/formats.md 2.5) and writes one SVG chart, one line per report, the target as a dashed
line. A report of an operator who follows advice (--protocol operator-follows-advice) also
marks where the operator started each motion it was advised ("+tilt"). Standard library
only, so it runs wherever uscal's tests run.

    scripts/plot_live_precision.py OUT.svg LABEL=R.json [LABEL=R.json ...] [--target 0.5]
"""
import json
import sys

WIDTH, HEIGHT = 720, 420
LEFT, RIGHT, TOP, BOTTOM = 70, 20, 30, 60
COLOURS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"]


def series(path):
    with open(path, encoding="utf-8") as f:
        report = json.load(f)
    history = report["live"]["history"]
    points = [(s["frames"], s["precision_mm"]) for s in history if s["determined"]]
    # Reaction times in frames: the history's frames per second of scan time.
    last = history[-1] if history else {"frames": 0, "time_s": 0}
    rate = last["frames"] / last["time_s"] if last["time_s"] > 0 else 0
    reactions = [(r["start_s"] * rate, r["motion"])
                 for r in (report.get("operator") or {}).get("reactions", [])]
    return points, reactions


def main(argv):
    target = 0.5
    if "--target" in argv:
        i = argv.index("--target")
        target = float(argv[i + 1])
        del argv[i:i + 2]
    if len(argv) < 3:
        sys.exit(__doc__)
    out, pairs = argv[1], [a.split("=", 1) for a in argv[2:]]
    data = [(label, *series(path)) for label, path in pairs]
    max_frames = int(max([f for _, s, _ in data for f, _ in s] + [1]))
    y_max = 2.0
    plot_w, plot_h = WIDTH - LEFT - RIGHT, HEIGHT - TOP - BOTTOM

    def x(frames):
        return LEFT + plot_w * frames / max_frames

    def y(mm):
        return TOP + plot_h * (1 - min(mm, y_max) / y_max)

    parts = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{WIDTH}" height="{HEIGHT}" '
             'font-family="sans-serif" font-size="12">',
             f'<rect width="{WIDTH}" height="{HEIGHT}" fill="white"/>',
             f'<text x="{WIDTH / 2}" y="18" text-anchor="middle">Predicted precision of the '
             'image corner while scanning (simulated, 30 frames/s)</text>']
    for k in range(0, 5):
        mm = y_max * k / 4
        parts.append(f'<line x1="{LEFT}" x2="{WIDTH - RIGHT}" y1="{y(mm)}" y2="{y(mm)}" '
                     'stroke="#ddd"/>')
        parts.append(f'<text x="{LEFT - 6}" y="{y(mm) + 4}" text-anchor="end">{mm:.1f}</text>')
    step = max(1, round(max_frames / 6 / 50) * 50)
    for frames in range(0, max_frames + 1, step):
        parts.append(f'<text x="{x(frames)}" y="{HEIGHT - BOTTOM + 18}" '
                     f'text-anchor="middle">{frames}</text>')
    parts.append(f'<text x="{LEFT + plot_w / 2}" y="{HEIGHT - 20}" text-anchor="middle">'
                 'frames received</text>')
    parts.append(f'<text x="16" y="{TOP + plot_h / 2}" text-anchor="middle" '
                 f'transform="rotate(-90 16 {TOP + plot_h / 2})">predicted precision (mm)</text>')
    parts.append(f'<line x1="{LEFT}" x2="{WIDTH - RIGHT}" y1="{y(target)}" y2="{y(target)}" '
                 'stroke="black" stroke-dasharray="6,4"/>')
    parts.append(f'<text x="{WIDTH - RIGHT - 4}" y="{y(target) - 6}" text-anchor="end">'
                 f'target {target} mm</text>')
    for i, (label, points, reactions) in enumerate(data):
        colour = COLOURS[i % len(COLOURS)]
        if points:
            path = " ".join(f"{x(f):.1f},{y(p):.1f}" for f, p in points)
            parts.append(f'<polyline points="{path}" fill="none" stroke="{colour}" '
                         'stroke-width="2"/>')
        for k, (frames, motion) in enumerate(reactions):
            top = TOP + plot_h - 40 - 16 * (i % 4) - 64 * k
            parts.append(f'<line x1="{x(frames):.1f}" x2="{x(frames):.1f}" y1="{top:.1f}" '
                         f'y2="{TOP + plot_h}" stroke="{colour}" stroke-dasharray="2,3"/>')
            parts.append(f'<text x="{x(frames) + 3:.1f}" y="{top + 10:.1f}" fill="{colour}">'
                         f'+{motion}</text>')
        parts.append(f'<text x="{LEFT + 10}" y="{TOP + 16 + 16 * i}" fill="{colour}">'
                     f'{label}</text>')
    parts.append(f'<rect x="{LEFT}" y="{TOP}" width="{plot_w}" height="{plot_h}" fill="none" '
                 'stroke="black"/>')
    parts.append("</svg>")
    with open(out, "w", encoding="utf-8") as f:
        f.write("\n".join(parts) + "\n")


if __name__ == "__main__":
    main(sys.argv)

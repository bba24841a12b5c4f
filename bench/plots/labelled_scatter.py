"""What the benchmark figures share: series of points on log-log axes (matplotlib), a label
beside each point where it covers no other label, marker, line or the legend, and the
legend inside the axes where it covers the fewest points.

A figure's script (bench/plots/NAME.py) reads its benchmark's CSV file and calls draw();
run as `python3 bench/plots/NAME.py CSV PNG`. Without matplotlib it says so and exits 77
(the test's "skipped")."""

import argparse
import csv
import math
import sys
from dataclasses import dataclass, field

MISSING_MATPLOTLIB = 77

try:
    import matplotlib

    matplotlib.use("Agg")  # files only: no display needed
    import matplotlib.pyplot as plt
    from matplotlib.ticker import FuncFormatter, LogLocator, NullFormatter
except ImportError:
    print(f"{sys.argv[0]}: needs matplotlib (Debian: python3-matplotlib, in deploy/install-deps.sh)", file=sys.stderr)
    sys.exit(MISSING_MATPLOTLIB)

# A qualitative palette that stays apart in print and for colour-blind readers (Okabe-Ito),
# and a marker per series, so that series are told apart without colour too.
PALETTE = ["#0072B2", "#D55E00", "#009E73", "#CC79A7", "#56B4E9", "#E69F00", "#000000", "#999999"]
MARKERS = ["o", "s", "^", "D", "v", "P", "X", "*"]


@dataclass
class Point:
    x: float
    y: float
    label: str = ""


@dataclass
class Series:
    name: str
    points: list = field(default_factory=list)
    connect: bool = False  # a line through the points in order


def arguments(description, extra=None):
    """The command line every figure takes: CSV PNG, and the figure's own options (`extra`
    adds them to the parser)."""
    parser = argparse.ArgumentParser(description=description)
    parser.add_argument("csv", help="the benchmark's CSV file")
    parser.add_argument("png", help="the plot to write")
    if extra:
        extra(parser)
    return parser.parse_args()


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def _floor_for_zeros(series):
    """Where a y of 0 is drawn on a log axis: a decade below the smallest positive y."""
    positive = [p.y for s in series for p in s.points if p.y > 0]
    return 10 ** (math.floor(math.log10(min(positive))) - 1) if positive else 1e-9


def draw(series, png, title, xlabel, ylabel, lines=()):
    """Writes the figure. `lines` are horizontal reference lines: (y, legend name)."""
    series = [s for s in series if s.points]
    floor = _floor_for_zeros(series)
    fig, ax = plt.subplots(figsize=(12, 8), dpi=100)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_title(title)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.grid(True, which="major", color="#dddddd", linewidth=0.6)
    ax.set_axisbelow(True)
    placed = []  # (series index, x, y, label)
    drawn = []  # each series' points as drawn: (x, y)
    for i, s in enumerate(series):
        colour = PALETTE[i % len(PALETTE)]
        xs = [p.x for p in s.points]
        ys = [p.y if p.y > 0 else floor for p in s.points]
        drawn.append(list(zip(xs, ys)))
        ax.plot(xs, ys, linestyle="-" if s.connect else "none", linewidth=0.9, color=colour,
                marker=MARKERS[i % len(MARKERS)], markersize=6, label=s.name)
        for p, y in zip(s.points, ys):
            text = p.label if p.y > 0 else (p.label + " (0)" if p.label else "0")
            if text:
                placed.append((i, p.x, y, text))
    for y, name in lines:
        ax.axhline(y, color="#555555", linestyle="--", linewidth=0.9, label=name)
    # Room around the outermost points for their labels.
    ax.margins(x=0.08, y=0.08)
    _label_ticks(ax.xaxis, *ax.get_xlim())
    _label_ticks(ax.yaxis, *ax.get_ylim())
    legend = ax.legend(loc="best", framealpha=0.92, fontsize=9)
    fig.tight_layout()
    fig.canvas.draw()
    _place_labels(fig, ax, legend, series, drawn, placed)
    fig.savefig(png)
    plt.close(fig)


def _label_ticks(axis, lo, hi):
    """A label at every decade (not every third), and at 2 and 5 between them on an axis of
    three decades or fewer; plain numbers on an axis within 1e-4..1e5, powers of ten on one
    that reaches further."""
    plain = lo >= 1e-4 and hi <= 1e5

    def text(value, _position):
        if plain:
            return f"{value:g}"
        exponent = math.floor(math.log10(value) + 1e-9)
        mantissa = round(value / 10**exponent, 6)
        return f"$10^{{{exponent}}}$" if mantissa == 1 else f"${mantissa:g}\\times10^{{{exponent}}}$"

    axis.set_major_locator(LogLocator(base=10, numticks=40))
    axis.set_major_formatter(FuncFormatter(text))
    if math.log10(hi / lo) <= 3:
        axis.set_minor_locator(LogLocator(base=10, subs=(2, 5), numticks=40))
        axis.set_minor_formatter(FuncFormatter(text))
    else:
        axis.set_minor_locator(LogLocator(base=10, subs=tuple(range(2, 10)), numticks=40))
        axis.set_minor_formatter(NullFormatter())


def _overlap(a, b):
    """The area two boxes (x0, y0, x1, y1) share."""
    w = min(a[2], b[2]) - max(a[0], b[0])
    h = min(a[3], b[3]) - max(a[1], b[1])
    return w * h if w > 0 and h > 0 else 0.0


def _distance(box, x, y):
    """From a point to the nearest point of a box (0 inside it)."""
    return math.hypot(max(box[0] - x, 0, x - box[2]), max(box[1] - y, 0, y - box[3]))


def _place_labels(fig, ax, legend, series, drawn, placed):
    """Puts each label, greedily in turn, at the first of a ring of positions around its point
    (nearest first) that covers nothing drawn, is clearly nearer its own point than any other and stays
    inside the axes; a label moved out past the first ring gets a leader line to its point.
    When no position is free, the one that covers least."""
    renderer = fig.canvas.get_renderer()
    to_pixels = ax.transData.transform
    frame = ax.get_window_extent(renderer)
    inside = (frame.x0 + 2, frame.y0 + 2, frame.x1 - 2, frame.y1 - 2)
    obstacles = []
    centres = [to_pixels(xy) for points in drawn for xy in points]
    box = legend.get_window_extent(renderer)
    obstacles.append((box.x0 - 4, box.y0 - 4, box.x1 + 4, box.y1 + 4))
    marker = 5  # pixels around a point's centre
    for i, s in enumerate(series):
        pixels = [to_pixels(xy) for xy in drawn[i]]
        for px, py in pixels:
            obstacles.append((px - marker, py - marker, px + marker, py + marker))
        if s.connect:  # the line between points, as a chain of small boxes
            for (ax0, ay0), (ax1, ay1) in zip(pixels, pixels[1:]):
                steps = max(1, int(math.hypot(ax1 - ax0, ay1 - ay0) / 6))
                for k in range(1, steps):
                    qx, qy = ax0 + (ax1 - ax0) * k / steps, ay0 + (ay1 - ay0) * k / steps
                    obstacles.append((qx - 1.5, qy - 1.5, qx + 1.5, qy + 1.5))
    points_per_pixel = 72.0 / fig.dpi
    # Directions, right first (where a reader looks for a point's label), then the diagonals,
    # then between them.
    directions = [(1, 0), (1, 1), (1, -1), (0, 1), (0, -1), (-1, 0), (-1, 1), (-1, -1),
                  (1, 0.5), (1, -0.5), (0.5, 1), (0.5, -1), (-0.5, 1), (-0.5, -1), (-1, 0.5), (-1, -0.5)]
    for i, x, y, text in placed:
        colour = PALETTE[i % len(PALETTE)]
        probe = ax.text(0, 0, text, fontsize=9)
        extent = probe.get_window_extent(renderer)
        probe.remove()
        w, h = extent.width, extent.height
        px, py = to_pixels((x, y))
        best = None
        for ring in (1, 2, 3, 4.5, 6.5, 9):
            for dx, dy in directions:
                # The gap between the point and the label's nearest edge.
                gap = 7 * ring
                ox, oy = dx * gap, dy * gap
                left = px + ox if dx > 0.3 else px + ox - w if dx < -0.3 else px + ox - w / 2
                bottom = py + oy if dy > 0.3 else py + oy - h if dy < -0.3 else py + oy - h / 2
                candidate = (left, bottom, left + w, bottom + h)
                outside = (candidate[0] < inside[0] or candidate[1] < inside[1] or candidate[2] > inside[2]
                           or candidate[3] > inside[3])
                # A label about as near another point as its own would be read as that one's.
                own = _distance(candidate, px, py)
                misleading = sum(1 for cx, cy in centres
                                 if (cx, cy) != (px, py) and _distance(candidate, cx, cy) < own + 10)
                cost = (sum(_overlap(candidate, o) for o in obstacles) + 1000 * misleading
                        + (1e9 if outside else 0))
                if best is None or cost < best[0]:
                    best = (cost, ring, dx, dy, ox, oy, candidate)
                if cost == 0:
                    break
            if best[0] == 0:
                break
        _, ring, dx, dy, ox, oy, candidate = best
        obstacles.append(candidate)
        ax.annotate(text, xy=(x, y), xytext=(ox * points_per_pixel, oy * points_per_pixel), textcoords="offset points",
                    ha="left" if dx > 0.3 else "right" if dx < -0.3 else "center",
                    va="bottom" if dy > 0.3 else "top" if dy < -0.3 else "center", fontsize=9, color=colour,
                    arrowprops=dict(arrowstyle="-", color=colour, linewidth=0.6, shrinkA=0, shrinkB=4)
                    if ring > 1 else None)

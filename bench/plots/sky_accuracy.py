"""sky-accuracy.png from bench_sky_accuracy's sky-accuracy.csv: the optical depth's max
relative error against time per ray, per method (docs/sky-accuracy.md).

    python3 bench/plots/sky_accuracy.py sky-accuracy.csv sky-accuracy.png"""

from labelled_scatter import Point, Series, arguments, draw, read_rows

# The thesis shaders in float, as the shading language runs them; the corrected methods in
# double (the CSV has every precision).
FAMILIES = [  # legend, precision, methods, connected
    ("cielo listing (float)", "float", {"thesis-analytic"}, False),
    ("exact form (double)", "double", {"exact"}, False),
    ("exact form (float)", "float", {"exact"}, False),
    ("cielo_trapecio (float)", "float", {"trapezoid-defaults", "trapezoid-dome", "trapezoid-k", "trapezoid-increment"},
     False),
    ("bounded-step GL8 (double)", "double", {"bounded-step"}, True),
    ("Gauss-Legendre n=4..64 (double)", "double", {"gauss-legendre"}, True),
    ("radial Chapman (double)", "double", {"radial-chapman"}, False),
    ("radial Gauss-Legendre (double)", "double", {"radial-gauss-legendre"}, True),
]


def label(row):
    """A point's label: what sets it apart within its series."""
    method, parameter = row["method"], row["parameter"]
    if method in ("trapezoid-defaults", "trapezoid-dome"):
        return method.split("-")[1]
    if method in ("exact", "radial-chapman"):
        return ""  # alone in its series
    if not method.startswith("trapezoid-"):
        return parameter
    settings = dict(word.split("=") for word in parameter.split())  # "k=70 min=0.00100 max=0.500"
    if method == "trapezoid-k":
        return "k=" + settings["k"]
    return ("steps %g..%g" % (float(settings["min"]), float(settings["max"]))).replace("e-0", "e-")


def main():
    args = arguments(__doc__)
    rows = read_rows(args.csv)
    series = [Series(name, [Point(float(r["ns_per_ray"]), float(r["max_abs_rel_tau"]), label(r)) for r in rows
                            if r["precision"] == precision and r["method"] in methods], connect)
              for name, precision, methods, connect in FAMILIES]
    draw(series, args.png, title="Optical depth: max relative error against time per ray (thesis dome, te = 20)",
         xlabel="ns per ray (x 240,000 for a 600x400 frame)", ylabel="max |relative error of tau|")


if __name__ == "__main__":
    main()

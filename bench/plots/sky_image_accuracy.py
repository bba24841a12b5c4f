"""sky-image-accuracy.png from bench_sky_accuracy's sky-image-accuracy.csv: the thesis sky
frame's mean CIEDE2000 against the reference image, by time per image (docs/sky-accuracy.md).

    python3 bench/plots/sky_image_accuracy.py sky-image-accuracy.csv sky-image-accuracy.png"""

from labelled_scatter import Point, Series, arguments, draw, read_rows

FAMILIES = [  # legend, method, precision, connected
    ("cielo listing (float)", "thesis-analytic", "float", False),
    ("exact form (float)", "exact", "float", False),
    ("exact form (double)", "exact", "double", False),
    ("cielo_trapecio march (float)", "trapezoid", "float", False),
    ("bounded-step (float)", "bounded-step", "float", True),
    ("bounded-step (double)", "bounded-step", "double", True),
    ("Gauss-Legendre n=4,16,64 (double)", "gauss-legendre", "double", True),
]


def main():
    args = arguments(__doc__)
    rows = read_rows(args.csv)
    series = [Series(name, [Point(float(r["ms_per_image"]), float(r["mean_dE00"]),
                                  "" if method == "exact" else r["parameter"]) for r in rows
                            if r["method"] == method and r["precision"] == precision], connect)
              for name, method, precision, connect in FAMILIES]
    draw(series, args.png,
         title="Thesis sky frame 600x400: mean CIEDE2000 against the reference image, by time per image",
         xlabel="ms per image (the sky integral alone, one thread)",
         ylabel="mean ΔE 2000 (tone-mapped, exposure 1)")


if __name__ == "__main__":
    main()

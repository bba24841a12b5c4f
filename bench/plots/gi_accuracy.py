"""gi-accuracy.png from bench_gi_accuracy's gi-accuracy.csv: the Cornell box's RMSE against
the brute-force reference, by render time, for brute force and the irradiance cache with and
without its gradients (docs/gi-accuracy.md).

    python3 bench/plots/gi_accuracy.py gi-accuracy.csv gi-accuracy.png [--size 96]"""

from labelled_scatter import Point, Series, arguments, draw, read_rows

FAMILIES = ["brute force", "cache, 64 rays", "cache, 256 rays", "cache, 64 rays, no gradients",
            "cache, 256 rays, no gradients"]
REFERENCE = "reference noise (estimated)"


def main():
    args = arguments(__doc__, lambda p: p.add_argument("--size", type=int, default=96,
                                                       help="the image's width and height (bench_gi_accuracy --size)"))
    rows = read_rows(args.csv)

    def label(r):  # a brute-force point by its rays, a cached one by its maxerror
        return "%g rays" % float(r["rays"]) if float(r["maxerror"]) == 0 else "e=%g" % float(r["maxerror"])

    series = [Series(name, [Point(float(r["seconds"]), float(r["rmse_linear_rgb"]), label(r)) for r in rows
                            if r["method"] == name], True) for name in FAMILIES]
    reference = [r for r in rows if r["method"] == REFERENCE]
    rays = reference[0]["rays"] if reference else "?"
    draw(series, args.png,
         title=f"Cornell box {args.size}x{args.size}: RMSE against brute force, {rays} rays",
         xlabel="render time (s)", ylabel="RMSE (linear RGB)",
         lines=[(float(r["rmse_linear_rgb"]), REFERENCE) for r in reference])


if __name__ == "__main__":
    main()

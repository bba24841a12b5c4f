"""sampling-error.png from bench_sampling_error's sampling-error.csv: the image's RMSE
against a 16x16 reference, by render time, for PixelSamples 1x1 to 8x8 (docs/sampling).

    python3 bench/plots/sampling_error.py sampling-error.csv sampling-error.png [--size 240x160]"""

from labelled_scatter import Point, Series, arguments, draw, read_rows


def main():
    args = arguments(__doc__, lambda p: p.add_argument("--size", default="240x160",
                                                       help="the frame's WIDTHxHEIGHT (bench_sampling_error --width, --height)"))
    rows = read_rows(args.csv)
    series = [Series("DOF + motion + area light",
                     [Point(float(r["seconds"]), float(r["rmse_linear_rgb"]), r["pixel_samples"]) for r in rows], True)]
    draw(series, args.png, title=f"Image RMSE against a 16x16 reference, {args.size}",
         xlabel="render time (s)", ylabel="RMSE (linear RGB)")


if __name__ == "__main__":
    main()

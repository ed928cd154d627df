#!/usr/bin/env python3
"""Edge quality of unfurl's anti-aliasing against a 16-sample reference (README, --fxaa).

    python3 tools/aa-quality.py [build/unfurl] [SCENE] [--size 960x540] [--at 1]

Draws the scene's first view with `unfurl still` at twice the size with 4 samples (16 samples a
final pixel) and box-filters it down in linear light (oiiotool), then draws it at the size with 1
sample, 1 sample and --fxaa, and 4 samples, and prints each one's mean and 99th-percentile
absolute channel error against the reference over the picture's middle (the overlays, whose text
is laid out for each size, left out), 0..1. Needs openimageio-tools (installed by setup).
"""
import argparse, os, subprocess, sys, tempfile

ap = argparse.ArgumentParser()
ap.add_argument("unfurl", nargs="?", default="build/unfurl")
ap.add_argument("scene", nargs="?", default="scenes/six_bar.toml")
ap.add_argument("--size", default="960x540")
ap.add_argument("--at", default="1")
a = ap.parse_args()
w, h = (int(v) for v in a.size.split("x"))
crop = f"{w * 7 // 12}x{h * 2 // 3}+{w * 5 // 24}+{h // 9}"  # the middle, clear of caption and scale bar
work = tempfile.mkdtemp(prefix="aa-quality-")


def run(*cmd):
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode:
        sys.exit(f"{' '.join(cmd)}: exit {r.returncode}\n{r.stderr}")


def still(name, size, *flags):
    path = os.path.join(work, name + ".png")
    run(a.unfurl, "still", a.scene, "--at", a.at, "--size", size, *flags, "-o", path)
    return path


big = still("reference_2x", f"{2 * w}x{2 * h}", "--msaa", "4")
ref = os.path.join(work, "reference.png")
run("oiiotool", big, "--colorconvert", "sRGB", "linear", "--resize:filter=box", f"{w}x{h}",
    "--colorconvert", "linear", "sRGB", "-d", "uint8", "-o", ref)


def errors(path):
    # per pixel the mean over R, G, B of |picture - reference|, as 8-bit grey
    exr, pgm = os.path.join(work, "d.exr"), os.path.join(work, "d.pgm")
    run("oiiotool", path, "--ch", "R,G,B", "--cut", crop, ref, "--ch", "R,G,B", "--cut", crop, "--absdiff",
        "--chsum", "--mulc", str(1.0 / 3.0), "-d", "float", "-o", exr)
    run("oiiotool", exr, "-d", "uint8", "-o", pgm)
    data = open(pgm, "rb").read()
    fields = data.split(b"\n", 3)  # P5, size, maximum, pixels
    return sorted(fields[3])


print(f"{a.scene} at {a.at}, {a.size}, against 16 samples a pixel; the middle {crop}")
for label, flags in (("1 sample", ["--msaa", "1"]), ("1 sample + --fxaa", ["--msaa", "1", "--fxaa"]),
                     ("4 samples", ["--msaa", "4"])):
    v = errors(still(label.replace(" ", "_").replace("+", "").replace("-", ""), a.size, *flags))
    n = len(v)
    print(f"  {label:18s} mean {sum(v) / n / 255:.4f}   p99 {v[int(0.99 * n)] / 255:.3f}")

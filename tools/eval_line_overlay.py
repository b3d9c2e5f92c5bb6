#!/usr/bin/env python3
"""Draws the line evaluation's diagnosis onto the eval's debug sheets (a diagnosis aid only).

Usage:
  AIBO_EVAL_LINES_DEBUG=DIR AIBO_EVAL_DEBUG=1 AIBO_EVAL_DEBUG_COL=1 \
      aibo-sim eval --scenario lab --seed 1 2> DIR/debug.txt
  tools/eval_line_overlay.py DIR/debug.txt DIR [--scale 3]

For every sheet DIR/{stand,walk}_N.png (original | segmented | truth labels) writes
DIR/lines_{stand,walk}_N.png: the segmented panel scaled up with the truth pieces (detectable:
green, missed: magenta, others: grey), the edge points (field line: yellow, border: cyan) and
the reported lines (field lines: red, borders: blue), the truth junctions in view (green
circles) and the reported intersections (crosses: red, blue with a border). Needs python3-pil
(Debian's /usr/bin/python3).
"""
import re
import sys

from PIL import Image, ImageDraw

W, H = 208, 160


def parse(path):
    frames = {}
    cur = None
    num = r"(-?[\d.]+)"
    for line in open(path):
        m = re.match(r"frame (\d+) \((standing|walking)\)", line)
        if m:
            cur = {"truth": [], "reported": [], "edges": [], "missed": set(), "tj": [], "rj": []}
            frames[("stand" if m.group(2) == "standing" else "walk", int(m.group(1)))] = cur
            continue
        if cur is None:
            continue
        m = re.match(r"\s+truth feature (\d+)( circle)?: \(%s,%s\)-\(%s,%s\).*?(detectable)?$" % (num, num, num, num), line)
        if m:
            cur["truth"].append((tuple(float(m.group(i)) for i in range(3, 7)), m.group(7) is not None))
            continue
        m = re.match(r"\s+reported (border|line): \(%s,%s\)-\(%s,%s\)" % (num, num, num, num), line)
        if m:
            cur["reported"].append((tuple(float(m.group(i)) for i in range(2, 6)), m.group(1) == "border"))
            continue
        if line.strip().startswith("edges:"):
            for e in re.finditer(r"(\d+):\((-?\d+),(-?\d+)\)([bl])", line):
                cur["edges"].append((int(e.group(2)), int(e.group(3)), e.group(4) == "b"))
            continue
        m = re.match(r"\s+(truth|reported) junction .*?at \(%s,%s\)( border)?" % (num, num), line)
        if m:
            cur["tj" if m.group(1) == "truth" else "rj"].append((float(m.group(2)), float(m.group(3)), m.group(4) is not None))
            continue
        m = re.match(r"\s+missed piece (\d+)", line)
        if m:
            cur["missed"].add(int(m.group(1)))
    return frames


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    frames = parse(sys.argv[1])
    out_dir = sys.argv[2]
    scale = int(sys.argv[4]) if len(sys.argv) > 4 and sys.argv[3] == "--scale" else 3
    for (kind, n), fr in sorted(frames.items()):
        try:
            sheet = Image.open("%s/%s_%d.png" % (out_dir, kind, n)).convert("RGB")
        except OSError:
            continue
        seg = sheet.crop((W, 0, 2 * W, H)).resize((W * scale, H * scale), Image.NEAREST)
        d = ImageDraw.Draw(seg)
        s = lambda v: (v + 0.5) * scale
        for i, (p, det) in enumerate(fr["truth"]):
            colour = (255, 0, 255) if i in fr["missed"] else (0, 200, 0) if det else (128, 128, 128)
            d.line([s(p[0]), s(p[1]), s(p[2]), s(p[3])], fill=colour, width=1)
            d.text((s(p[0]), s(p[1])), str(i), fill=colour)
        for (p, border) in fr["reported"]:
            d.line([s(p[0]), s(p[1]), s(p[2]), s(p[3])], fill=(0, 0, 255) if border else (255, 0, 0), width=2)
        for (x, y, border) in fr["edges"]:
            c = (0, 255, 255) if border else (255, 255, 0)
            d.rectangle([s(x) - 1, s(y) - 1, s(x) + 1, s(y) + 1], fill=c)
        for (x, y, _) in fr["tj"]:
            d.ellipse([s(x) - 6, s(y) - 6, s(x) + 6, s(y) + 6], outline=(0, 160, 0), width=2)
        for (x, y, border) in fr["rj"]:
            c = (0, 0, 255) if border else (255, 0, 0)
            d.line([s(x) - 5, s(y) - 5, s(x) + 5, s(y) + 5], fill=c, width=2)
            d.line([s(x) - 5, s(y) + 5, s(x) + 5, s(y) - 5], fill=c, width=2)
        seg.save("%s/lines_%s_%d.png" % (out_dir, kind, n))


if __name__ == "__main__":
    main()

"""Draws the extension's icon, extension/images/icon.png (256x256): a small behavior tree (a Sequence
with a Fallback and an action below it) in BT.CPP's status colours on a dark tile.

    .venv/bin/python extension/scripts/icon.py
"""
from pathlib import Path

from PIL import Image, ImageDraw

S = 4  # drawn at 4x, then downsampled: smooth edges
W = 256 * S
OUT = Path(__file__).resolve().parents[1] / "images" / "icon.png"


def box(d, cx, cy, w, h, fill, outline=None):
    d.rounded_rectangle([cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2], radius=h * 0.28, fill=fill,
                        outline=outline, width=int(3 * S))


def main():
    img = Image.new("RGBA", (W, W), (0, 0, 0, 0))
    d = ImageDraw.Draw(img)
    d.rounded_rectangle([0, 0, W - 1, W - 1], radius=48 * S, fill=(22, 34, 46, 255))
    edge = (120, 150, 170, 255)
    # positions (in 256 units): root, two children, two leaves under the left child
    root, left, right = (128, 58), (76, 134), (184, 134)
    leaves = [(44, 206), (108, 206)]
    u = lambda p: (p[0] * S, p[1] * S)
    for a, b in [(root, left), (root, right), (left, leaves[0]), (left, leaves[1])]:
        (ax, ay), (bx, by) = u(a), u(b)
        mid = (ay + by) / 2
        d.line([(ax, ay), (ax, mid), (bx, mid), (bx, by)], fill=edge, width=int(7 * S), joint="curve")
    # the Sequence (root, running: amber) with its arrow
    box(d, *u(root), 92 * S, 46 * S, (236, 170, 48, 255))
    cx, cy = u(root)
    d.line([(cx - 22 * S, cy), (cx + 16 * S, cy)], fill=(22, 34, 46, 255), width=int(8 * S))
    d.polygon([(cx + 26 * S, cy), (cx + 10 * S, cy - 12 * S), (cx + 10 * S, cy + 12 * S)], fill=(22, 34, 46, 255))
    # the Fallback (success: green) with its "?"
    box(d, *u(left), 72 * S, 40 * S, (76, 190, 120, 255))
    lx, ly = u(left)
    d.arc([lx - 10 * S, ly - 15 * S, lx + 10 * S, ly + 3 * S], 180, 90, fill=(22, 34, 46, 255), width=int(6 * S))
    d.line([(lx, ly + 3 * S), (lx, ly + 7 * S)], fill=(22, 34, 46, 255), width=int(6 * S))
    d.ellipse([lx - 4 * S, ly + 11 * S, lx + 4 * S, ly + 19 * S], fill=(22, 34, 46, 255))
    # an action (idle: grey-blue outline) on the right
    box(d, *u(right), 72 * S, 40 * S, (40, 60, 78, 255), outline=(150, 190, 220, 255))
    # leaves: one failed (red), one succeeded (green)
    box(d, *u(leaves[0]), 52 * S, 34 * S, (220, 80, 80, 255))
    box(d, *u(leaves[1]), 52 * S, 34 * S, (76, 190, 120, 255))
    img.resize((256, 256), Image.LANCZOS).save(OUT)
    print(OUT)


if __name__ == "__main__":
    main()

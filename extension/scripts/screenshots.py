"""The marketplace README's pictures (extension/images/*.png), cropped from the screenshots that the
code-server end-to-end test takes of the real extension (bash scripts/e2e writes them to build/e2e/).

    .venv/bin/python extension/scripts/screenshots.py [build/e2e]
"""
import sys
from pathlib import Path

from PIL import Image

IMAGES = Path(__file__).resolve().parents[1] / "images"
#: picture -> (the e2e screenshot's name after its number, the box to keep in the 1400x900 page)
PICTURES = {
    "squiggle-quick-fix.png": ("quick-fix-menu", (345, 35, 1100, 360)),
    "tree-view.png": ("tree-view", (345, 35, 1100, 430)),
    "simulation-report.png": ("simulation-report", (345, 35, 1100, 880)),
    "new-user-setup.png": ("new-user-offer", (345, 35, 1400, 880)),
}


def main(src: Path) -> None:
    for out, (name, box) in PICTURES.items():
        shots = sorted(src.glob(f"[0-9][0-9]-{name}.png"))
        if not shots:
            raise SystemExit(f"no {name} screenshot in {src}: run bash scripts/e2e first")
        img = Image.open(shots[0]).convert("RGB").crop(box)
        img.save(IMAGES / out, optimize=True)
        print(f"{IMAGES / out}: {img.size[0]}x{img.size[1]} from {shots[0].name}")


if __name__ == "__main__":
    main(Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).resolve().parents[2] / "build" / "e2e")

"""Regenerate data/MANIFEST.csv (SHA-256, size, columns, numeric columns of every shipped data file).

Run after any intended change to a file in data/:

    .venv/bin/python tools/update_manifest.py          # rewrite data/MANIFEST.csv
    .venv/bin/python tools/update_manifest.py --check  # exit 1 if it is stale (what the test checks)

squeal.io.data compares each file with this manifest when it is first read and refuses an
edited one unless modified data is allowed (see its module docstring).
"""

import argparse
import sys
from pathlib import Path

from squeal.io.data import MANIFEST_NAME, build_manifest, manifest_text

DATA = Path(__file__).resolve().parents[1] / "data"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--check", action="store_true", help="only compare, exit 1 if stale")
    ap.add_argument("--data", type=Path, default=DATA, help="data directory (default: the checkout's data/)")
    a = ap.parse_args(argv)
    target = a.data / MANIFEST_NAME
    text = manifest_text(build_manifest(a.data))
    if a.check:
        same = target.is_file() and target.read_text(encoding="utf-8") == text
        print(f"{target}: {'up to date' if same else 'STALE (run tools/update_manifest.py)'}")
        return 0 if same else 1
    target.write_text(text, encoding="utf-8")
    print(f"wrote {target} ({text.count(chr(10)) - 3} files)")
    return 0


if __name__ == "__main__":
    sys.exit(main())

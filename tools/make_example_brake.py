"""Generate the worked example brake (meshes + model file) into a directory.

    python tools/make_example_brake.py DIR [--solid]

Writes DIR/pad_inboard.inp, DIR/pad_outboard.inp (and DIR/disc.inp with
``--solid``, a hatted disc of 8-node bricks) and DIR/brake.toml
(:func:`squeal.brake.example.write_example_brake`); then e.g.
``squeal modal --model DIR/brake.toml``.
"""

import argparse

from squeal.brake.example import write_example_brake


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("directory", help="where to write the files (created if needed)")
    p.add_argument("--solid", action="store_true", help="a solid (hatted) disc instead of shells")
    args = p.parse_args(argv)
    print(write_example_brake(args.directory, solid=args.solid))


if __name__ == "__main__":
    main()

"""``python -m squeal``: the command line (:mod:`squeal.cli`)."""

from squeal.cli.app import main

if __name__ == "__main__":
    main()

"""The thesis tables as package data (the checkout's ``data/``, read by :mod:`squeal.io.data`)."""

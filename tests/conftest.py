"""Shared test settings: no progress bars, no network, offline model hubs."""

import os

os.environ.setdefault("RGTOOLS_NO_PROGRESS", "1")
os.environ.setdefault("HF_HUB_OFFLINE", "1")
os.environ.setdefault("TRANSFORMERS_OFFLINE", "1")
os.environ.setdefault("MPLBACKEND", "Agg")

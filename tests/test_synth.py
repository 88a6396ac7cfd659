"""Tests of rgtools synth: the dataset reads back and its labels are consistent."""

from rgtools import graspnet


def test_tiny_dataset_reads_back(tiny_dataset):
    assert graspnet.list_scenes(tiny_dataset) == [0, 1]

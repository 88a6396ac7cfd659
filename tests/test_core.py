"""Shared infrastructure: atomic writes, catalogs, the CLI root."""

import json

import pytest
from typer.testing import CliRunner

from rgtools import catalog, fileio
from rgtools.errors import DataError
from rgtools.testing import run_cli


def test_atomic_write_replaces_and_leaves_no_temp(tmp_path):
    target = tmp_path / "a" / "b.json"
    fileio.write_json(target, {"b": 1, "a": [1, 2]})
    fileio.write_json(target, {"a": 2})
    assert json.loads(target.read_text()) == {"a": 2}
    assert [p.name for p in target.parent.iterdir()] == ["b.json"]


def test_atomic_write_gives_normal_permissions(tmp_path):
    import os

    target = tmp_path / "p.txt"
    fileio.write_text(target, "x")
    plain = tmp_path / "plain.txt"
    plain.write_text("x")
    assert os.stat(target).st_mode & 0o777 == os.stat(plain).st_mode & 0o777


def test_atomic_write_keeps_old_file_on_failure(tmp_path):
    target = tmp_path / "x.txt"
    fileio.write_text(target, "old")

    def broken(f):
        f.write(b"partial")
        raise RuntimeError("boom")

    with pytest.raises(RuntimeError):
        fileio.write_with(target, broken)
    assert target.read_text() == "old"
    assert [p.name for p in tmp_path.iterdir()] == ["x.txt"]


def test_canonical_json_is_order_independent():
    assert fileio.canonical_json({"b": 1, "a": 2}) == fileio.canonical_json({"a": 2, "b": 1})


def test_bundled_synthetic_catalog():
    cat = catalog.bundled_catalog("synthetic")
    assert len(cat) >= 20
    assert cat[0].parts == ["handle", "rim", "body"]
    assert cat[0].part_index("body") == 3


def test_malformed_catalog_is_one_line_error(tmp_path):
    bad = tmp_path / "catalog.json"
    bad.write_text('{"objects": [{"id": 1}]}')
    with pytest.raises(DataError, match="catalog.json: malformed catalog"):
        catalog.read_catalog(bad)


def test_cli_version(capsys):
    assert run_cli(["--version"]) == 0
    assert "rgtools" in capsys.readouterr().out


def test_data_error_pickles():
    import pickle

    err = pickle.loads(pickle.dumps(DataError("a/b.npz", "truncated")))
    assert isinstance(err, DataError) and str(err) == "a/b.npz: truncated"


def test_one_id_parser_for_every_command():
    from rgtools.errors import ConfigError
    from rgtools.ids import parse_ids, parse_obj_ids, parse_scene_ids

    assert parse_ids("3, 0-2,2") == [0, 1, 2, 3]
    assert parse_scene_ids("test_seen") == list(range(100, 130))
    assert parse_obj_ids(None) is None and parse_obj_ids(" ") is None
    for bad in ("1-x", "3-1", ",", "test_seen"):
        with pytest.raises(ConfigError, match="--objects"):
            parse_obj_ids(bad)


def test_export_and_project_take_split_names(tmp_path):
    """`--scenes test_seen` parses the same way for every command (it used to fail for export)."""
    from rgtools.cli import app

    for command in ("project", "export", "check"):
        extra = ["--out", str(tmp_path / "o")] if command == "export" else []
        result = CliRunner().invoke(app, [command, "--root", str(tmp_path / "missing"), "--scenes", "test_seen", *extra])
        assert "cannot parse" not in (result.output + str(result.exception)), command

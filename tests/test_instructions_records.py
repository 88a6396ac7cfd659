"""Instruction records: ids, schema, canonical JSONL round trips, malformed lines."""

import json

import pytest

from rgtools.errors import DataError
from rgtools.instructions import InstructionRecord, normalise_text, read_records, record_id, write_records
from rgtools.instructions.records import record_line, record_schema


def _rec(text="Where should I hold it so I don't burn my fingers?", part="handle", **kw):
    kw.setdefault("status", "approved")
    kw.setdefault("reviewer", "ann")
    kw.setdefault("time", "2026-12-13T10:00:00+00:00")
    return InstructionRecord.create("synthetic", 0, part, "question", "implicit", text, **kw)


def test_id_is_stable_and_depends_on_normalised_text():
    a = _rec("Where should I hold it?")
    b = _rec("  where should I HOLD it ")
    assert a.id == b.id
    assert a.id.startswith("synthetic-000-handle-iq-")
    assert _rec("Where should I grab it?").id != a.id
    assert record_id("synthetic", 0, None, "question", "implicit", "x y").split("-")[2] == "obj"
    assert record_id("graspnet", 8, "battery pack", "instruction", "explicit", "t").split("-")[2] == "battery_pack"
    assert normalise_text("Mug's  handle!") == "mug s handle"


def test_write_read_round_trip_is_sorted_and_byte_identical(tmp_path):
    recs = [_rec(f"text number {i} here") for i in range(5)]
    p1, p2 = tmp_path / "a.jsonl", tmp_path / "b.jsonl"
    write_records(p1, recs)
    write_records(p2, list(reversed(recs)))
    assert p1.read_bytes() == p2.read_bytes()
    back = read_records(p1)
    assert back == sorted(recs, key=lambda r: r.id)
    for line in p1.read_text().splitlines():
        assert list(json.loads(line)) == sorted(json.loads(line))


def test_schema_lists_every_field():
    schema = record_schema()
    assert set(schema["required"]) == set(json.loads(record_line(_rec())))


@pytest.mark.parametrize("bad, expect", [
    ("{not json", "not valid JSON"),
    ('{"id": "x"}', "not an instruction record"),
])
def test_malformed_line_names_file_and_line(tmp_path, bad, expect):
    p = tmp_path / "bad.jsonl"
    p.write_text(record_line(_rec()) + "\n\n" + bad + "\n")
    with pytest.raises(DataError) as info:
        read_records(p)
    assert f"{p}:3:" in str(info.value)
    assert expect in str(info.value)


@pytest.mark.parametrize("field, value", [("kind", "command"), ("status", "ok"), ("split", "val"),
                                          ("object_id", -1), ("time", "yesterday"), ("text", "")])
def test_bad_field_values_are_rejected(tmp_path, field, value):
    obj = _rec().to_json()
    obj[field] = value
    p = tmp_path / "bad.jsonl"
    p.write_text(json.dumps(obj) + "\n")
    with pytest.raises(DataError, match=r"bad\.jsonl:1:"):
        read_records(p)


def test_fast_check_agrees_with_the_json_schema():
    import jsonschema
    from hypothesis import given, settings
    from hypothesis import strategies as st

    from rgtools.instructions.records import _plainly_valid

    validator = jsonschema.Draft202012Validator(record_schema())
    base = _rec().to_json()
    values = st.one_of(st.none(), st.booleans(), st.integers(-2, 3), st.text(max_size=4),
                       st.sampled_from(["question", "implicit", "approved", "test", "synthetic", "Bad ID", "ok-id",
                                        "   ", "abc", "x" * 501, "2026-01-01"]))

    @settings(max_examples=300, deadline=None)
    @given(st.dictionaries(st.sampled_from([*base, "extra"]), values, max_size=4), st.sets(st.sampled_from(list(base))))
    def check(changes, dropped):
        obj = {k: v for k, v in {**base, **changes}.items() if k not in dropped}
        assert _plainly_valid(obj) == validator.is_valid(obj)

    check()

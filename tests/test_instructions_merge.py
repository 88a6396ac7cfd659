"""Merging reviewed instruction files: determinism, the conflict rule, duplicates, bad input."""

import itertools
import json

import pytest

from rgtools.errors import DataError
from rgtools.instructions import InstructionRecord, load_approved, read_records, write_records
from rgtools.instructions.merge import MergeConfig, merge_files, token_jaccard
from rgtools.instructions.records import record_line


def rec(text, object_id=0, part=None, kind="question", status="approved", reviewer="ann",
        time="2026-12-13T10:00:00+00:00", **kw):
    return InstructionRecord.create("synthetic", object_id, part, kind, "implicit", text, status=status,
                                    reviewer=reviewer, time=time, **kw)


@pytest.fixture
def review_files(tmp_path):
    shared = "What should I use to drink my hot coffee?"
    ann = [rec(shared), rec("Which thing keeps my tea warm?"), rec("Where do I hold it to avoid burns?", part="handle"),
           rec("What can I pour cold water into?", object_id=1, split="test")]
    bob = [rec(shared, reviewer="bob", time="2026-12-13T11:00:00+00:00"),
           rec("Which thing keeps my tea warm?", status="rejected", reviewer="bob", note="too vague"),
           rec("What can I pour cold water into?", object_id=1, reviewer="bob", split="train"),
           rec("What should I use to drink my hot coffee today?", reviewer="bob"),      # near duplicate
           rec("A draft nobody reviewed yet", status="draft", reviewer="")]
    paths = []
    for name, records in (("ann", ann), ("bob", bob)):
        path = tmp_path / f"{name}.jsonl"
        write_records(path, records)
        paths.append(path)
    return paths


def test_merge_is_deterministic_for_any_input_order(tmp_path, review_files):
    outputs = []
    for i, order in enumerate(itertools.permutations(review_files)):
        out = tmp_path / f"merged{i}.jsonl"
        merge_files(MergeConfig(inputs=order, out=out))
        outputs.append((out.read_bytes(), out.with_name(out.name.replace(".jsonl", ".report.json")).read_bytes()))
    assert len(set(o[0] for o in outputs)) == 1
    assert len(set(o[1] for o in outputs)) == 1


def test_conflict_rule_and_report(tmp_path, review_files):
    out = tmp_path / "merged.jsonl"
    result = merge_files(MergeConfig(inputs=tuple(review_files), out=out))
    merged = {r.text: r for r in read_records(out)}
    assert all(r.status == "approved" for r in merged.values())
    # One rejection wins over an approval, and the conflict is listed.
    assert "Which thing keeps my tea warm?" not in merged
    assert [c["resolved"] for c in result.status_conflicts] == ["rejected"]
    assert result.status_conflicts[0]["reviews"] == ["ann:approved", "bob:rejected"]
    # Both approvals: reviewers joined, latest time kept.
    coffee = merged["What should I use to drink my hot coffee?"]
    assert coffee.reviewer == "ann,bob" and coffee.time == "2026-12-13T11:00:00+00:00"
    # Split disagreement resolves to test.
    assert merged["What can I pour cold water into?"].split == "test"
    assert len(result.split_conflicts) == 1
    # The near duplicate is listed (kept unless asked), drafts are not written.
    assert any(d["id"] == coffee.id or d["similar_to"] == coffee.id for d in result.near_duplicates)
    assert "A draft nobody reviewed yet" not in merged and len(result.drafts) == 1
    report = json.loads((tmp_path / "merged.report.json").read_text())
    assert report["approved"] == len(merged) and report["status_conflicts"] == result.status_conflicts


def test_exact_duplicates_with_different_ids_are_dropped(tmp_path):
    a = rec("Hand me the thing for tea.")
    b = a.with_(id="handwritten-slug-1", text="hand me the thing, for tea")
    path = tmp_path / "a.jsonl"
    write_records(path, [a, b])
    result = merge_files(MergeConfig(inputs=(path,), out=tmp_path / "m.jsonl"))
    assert len(result.records) == 1 and result.exact_duplicates == [
        {"id": max(a.id, b.id), "dup_of": min(a.id, b.id)}]


def test_drop_near_duplicates(tmp_path, review_files):
    kept = merge_files(MergeConfig(inputs=tuple(review_files), out=tmp_path / "a.jsonl"))
    dropped = merge_files(MergeConfig(inputs=tuple(review_files), out=tmp_path / "b.jsonl",
                                      drop_near_duplicates=True))
    assert len(dropped.records) == len(kept.records) - len({d["id"] for d in kept.near_duplicates})


def test_ambiguous_text_across_targets_is_listed(tmp_path):
    path = tmp_path / "a.jsonl"
    write_records(path, [rec("Give me that one."), rec("Give me that one.", object_id=1)])
    result = merge_files(MergeConfig(inputs=(path,), out=tmp_path / "m.jsonl"))
    assert len(result.ambiguous) == 1 and len(result.ambiguous[0]["ids"]) == 2


@pytest.mark.parametrize("bad_line, expect", [
    ("{broken", "not valid JSON"),
    (None, "unknown target"),
])
def test_bad_input_gives_file_line_and_writes_nothing(tmp_path, review_files, bad_line, expect):
    bad = tmp_path / "bad.jsonl"
    good = record_line(rec("A fine question here?"))
    if bad_line is None:
        bad_line = record_line(rec("Which part is the spout?", part="spout"))
    bad.write_text(good + "\n" + bad_line + "\n")
    out = tmp_path / "merged.jsonl"
    with pytest.raises(DataError, match=rf"bad\.jsonl:2: .*{expect}"):
        merge_files(MergeConfig(inputs=(*review_files, bad), out=out))
    assert not out.exists() and not (tmp_path / "merged.report.json").exists()


def test_same_id_with_other_text_is_an_error(tmp_path):
    a = rec("Hand me the thing for tea.")
    b = a.with_(text="Something else entirely.")
    pa, pb = tmp_path / "a.jsonl", tmp_path / "b.jsonl"
    write_records(pa, [a])
    write_records(pb, [b])
    with pytest.raises(DataError, match="same id"):
        merge_files(MergeConfig(inputs=(pa, pb), out=tmp_path / "m.jsonl"))


def test_output_may_not_overwrite_an_input(review_files):
    from rgtools.errors import ConfigError

    with pytest.raises(ConfigError, match="also an input"):
        merge_files(MergeConfig(inputs=tuple(review_files), out=review_files[0]))


def test_load_approved_merges_files(tmp_path, review_files):
    records = load_approved(review_files, "synthetic")
    assert [r.id for r in records] == sorted(r.id for r in records)
    assert all(r.status == "approved" for r in records)
    assert load_approved(review_files, "graspnet") == []


def test_token_jaccard():
    assert token_jaccard("a b c", "a b c") == 1.0
    assert token_jaccard("a b", "c d") == 0.0


def test_merge_is_order_independent_for_random_reviews(tmp_path_factory):
    from hypothesis import HealthCheck, given, settings
    from hypothesis import strategies as st

    texts = [f"Which thing would help me with errand {i}?" for i in range(6)]
    review = st.tuples(st.sampled_from(texts), st.sampled_from(["approved", "rejected", "draft"]),
                       st.sampled_from(["ann", "bob", "cy"]), st.sampled_from(["train", "test"]),
                       st.integers(0, 3))

    @settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
    @given(st.lists(review, min_size=1, max_size=12), st.randoms(use_true_random=False))
    def check(reviews, rnd):
        records = [rec(t, status=s, reviewer=r, split=sp, time=f"2026-12-13T1{h}:00:00+00:00")
                   for t, s, r, sp, h in reviews]
        outputs = set()
        for attempt in range(3):
            shuffled = list(records)
            rnd.shuffle(shuffled)
            tmp = tmp_path_factory.mktemp("m")
            paths = []
            for k in range(2):
                path = tmp / f"r{k}.jsonl"
                path.write_text("".join(record_line(x) + "\n" for x in shuffled[k::2]))
                paths.append(path)
            if attempt % 2:
                paths.reverse()
            merge_files(MergeConfig(inputs=tuple(paths), out=tmp / "out.jsonl"))
            outputs.add((tmp / "out.jsonl").read_bytes() + (tmp / "out.report.json").read_bytes()
                        .replace(b"r0.jsonl", b"").replace(b"r1.jsonl", b""))
        assert len(outputs) == 1
        merged = read_records(tmp / "out.jsonl")
        for r in merged:
            statuses = {s for t, s, *_ in reviews if rec(t).id == r.id}
            assert "rejected" not in statuses and "approved" in statuses

    check()

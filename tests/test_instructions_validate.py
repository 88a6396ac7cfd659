"""Validation: name leaks with variants, explicit names, coverage, unknown targets; the shipped files pass."""

import pytest

from rgtools.instructions import InstructionRecord, bundled_instruction_files, load_approved, write_records
from rgtools.instructions.lexicon import TermMatcher, plural_forms, term_variants
from rgtools.instructions.targets import load_targets
from rgtools.instructions.validate import TargetChecker, ValidateConfig, check_record, run_validation


@pytest.fixture(scope="module")
def checker():
    return TargetChecker(load_targets("synthetic"))


def rec(text, object_id=0, part=None, kind="instruction", style="implicit", **kw):
    kw.setdefault("status", "approved")
    kw.setdefault("reviewer", "ann")
    return InstructionRecord.create("synthetic", object_id, part, kind, style, text, **kw)


def test_variants():
    assert {"knives", "knifes"} <= plural_forms("knife")
    assert "boxes" in plural_forms("box") and "strawberries" in plural_forms("strawberry")
    assert {"toothpaste tube", "toothpaste tubes", "toothpastetube"} <= term_variants("Toothpaste-Tube")
    matcher = TermMatcher(["power drill"])
    assert matcher.find("Hand me the POWER-DRILLS.") == ["power drills"]
    assert matcher.find("a powerdrill") == ["powerdrill"]
    assert matcher.find("a drilling power tool") == []


@pytest.mark.parametrize("text, object_id, part", [
    ("Bring me the mug.", 0, None),
    ("Bring me my coffee-mugs.", 0, None),
    ("Grab the thing by its handle.", 0, "handle"),           # a part target must not name its part
    ("Give me the shampoo for my hair.", 7, None),            # a synonym
    ("Pass me the knives.", 2, None),                          # irregular plural
    ("Hand me the toothpaste-tube.", 6, None),                 # hyphenated name
    ("Grab the drill by the battery.", 12, "battery pack"),  # object synonym and part synonym
    ("I want the Scotch roll.", 22, None),                     # brand
    ("Get the cracker-box.", 15, None),                        # category spelled with a hyphen
])
def test_implicit_leaks_are_errors(checker, text, object_id, part):
    errors, _ = check_record(rec(text, object_id, part), checker)
    assert any("names its target" in e for e in errors), errors


@pytest.mark.parametrize("text, object_id, part", [
    ("I need something to drink my coffee from.", 0, None),
    ("Lift the steaming coffee by the part that stays cool.", 0, "handle"),
    ("Handle the sharp kitchen utensil carefully.", 2, None),      # 'handle' is fine at object level
    ("Hand me what I use to moisturize my hands.", 10, None),
])
def test_clean_implicit_texts_pass(checker, text, object_id, part):
    assert check_record(rec(text, object_id, part), checker)[0] == []


def test_explicit_must_name_target_and_part(checker):
    assert check_record(rec("Pick up the mug.", style="explicit"), checker)[0] == []
    assert check_record(rec("Grasp the handle of the mug.", part="handle", style="explicit"), checker)[0] == []
    errors = check_record(rec("Pick it up.", style="explicit"), checker)[0]
    assert errors and "does not name its object" in errors[0]
    errors = check_record(rec("Pick up the mug.", part="rim", style="explicit"), checker)[0]
    assert errors and "does not name its part" in errors[0]


def test_unknown_targets_and_missing_reviewer(checker):
    assert "unknown object id 99" in check_record(rec("Give me that.", 99), checker)[0][0]
    assert "unknown part 'spout'" in check_record(rec("Give me that.", 0, "spout"), checker)[0][0]
    assert "has no reviewer" in check_record(rec("Give me that thing.", reviewer=""), checker)[0][0]


def test_other_object_names_are_warnings(checker):
    errors, warnings = check_record(rec("Bring me what goes with the banana.", 0), checker)
    assert errors == [] and any("banana" in w for w in warnings)


def test_file_line_messages_and_exit_status(tmp_path):
    path = tmp_path / "a.jsonl"
    write_records(path, [rec("Bring me the mug."), rec("I need something for my hot coffee.")])
    report = run_validation(ValidateConfig(files=(path,), coverage=False))
    assert not report.ok and len(report.errors) == 1
    line = [i for i, text in enumerate(path.read_text().splitlines(), 1) if "Bring me the mug" in text][0]
    assert str(report.errors[0]).startswith(f"{path}:{line}: implicit instruction names its target")


def test_coverage_counts_approved_implicit_records(tmp_path):
    texts = [f"Which thing would help with errand number {i}?" for i in range(5)]
    records = [rec(t, kind="question") for t in texts]
    records += [rec(t.replace("Which thing would help", "Bring me what helps").rstrip("?") + ".")
                for t in texts[:4]]
    records += [rec("Bring me what helps with the last errand.", status="rejected")]
    path = tmp_path / "a.jsonl"
    write_records(path, records)
    report = run_validation(ValidateConfig(files=(path,)))
    coverage = [str(e) for e in report.errors if "coverage" in str(e)]
    assert f"{path}: coverage: synthetic object 0 (mug) has 4 approved implicit instructions, expected at least 5" \
        in coverage
    assert not any("object 0 (mug) has" in e and "questions" in e for e in coverage)
    assert any("object 1 (cup)" in e for e in coverage)


def test_malformed_file_is_an_error(tmp_path):
    path = tmp_path / "bad.jsonl"
    path.write_text("{oops\n")
    report = run_validation(ValidateConfig(files=(path,), coverage=False))
    assert [str(e) for e in report.errors] == [f"{path}:1: not valid JSON (Expecting property name enclosed in "
                                                "double quotes at column 2)"]


@pytest.mark.parametrize("dataset", ["synthetic", "graspnet"])
def test_shipped_files_validate(dataset):
    files = bundled_instruction_files(dataset)
    assert files, f"no bundled instruction file for {dataset}"
    report = run_validation(ValidateConfig(files=tuple(files), strict=True))
    assert report.ok, "\n".join(str(e) for e in report.errors[:20])


@pytest.mark.parametrize("dataset", ["synthetic", "graspnet"])
def test_shipped_files_cover_every_target_with_a_test_split(dataset):
    targets = load_targets(dataset)
    records = load_approved(None, dataset)
    implicit = [r for r in records if r.style == "implicit"]
    for object_id, part in targets.targets():
        mine = [r for r in implicit if (r.object_id, r.part) == (object_id, part)]
        assert len(mine) >= 10
        num_test = sum(r.split == "test" for r in mine)
        assert 0 < num_test < len(mine) and num_test / len(mine) <= 0.3
        explicit = [r for r in records if r.style == "explicit" and (r.object_id, r.part) == (object_id, part)]
        assert explicit and {r.split for r in explicit} == {"train", "test"}
    assert all(r.reviewer for r in records)


@pytest.mark.parametrize("dataset", ["synthetic", "graspnet"])
def test_shipped_files_have_no_duplicates_or_ambiguous_texts(dataset):
    from rgtools.instructions.merge import merge_records
    from rgtools.instructions.records import read_records_with_lines

    sources = [(p, read_records_with_lines(p)) for p in bundled_instruction_files(dataset)]
    result = merge_records(sources)
    assert result.exact_duplicates == [] and result.near_duplicates == [] and result.ambiguous == []


def test_auto_review_rejects_leaks_and_approves_the_rest(tmp_path):
    from rgtools.instructions import read_records
    from rgtools.instructions.validate import ReviewConfig, auto_review

    drafts = tmp_path / "drafts.jsonl"
    good = rec("I need something to drink my coffee from.", status="draft", reviewer="")
    leak = rec("Bring me the coffee mug.", status="draft", reviewer="", note="model=m")
    write_records(drafts, [good, leak])
    kept = auto_review(ReviewConfig(drafts=drafts, out=tmp_path / "a.jsonl", reviewer="auto",
                                    time="2026-12-14T00:00:00+00:00"))
    assert {r.text: r.status for r in kept} == {good.text: "draft", leak.text: "rejected"}
    rejected = next(r for r in kept if r.status == "rejected")
    assert rejected.note.startswith("model=m; auto-rejected: implicit instruction names its target")
    assert rejected.reviewer == "auto"
    approved = auto_review(ReviewConfig(drafts=drafts, out=tmp_path / "b.jsonl", reviewer="auto",
                                        approve_valid=True, time="2026-12-14T00:00:00+00:00"))
    assert sorted(r.status for r in approved) == ["approved", "rejected"]
    assert read_records(tmp_path / "b.jsonl") == approved

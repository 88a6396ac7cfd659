"""``rgtools instructions ...`` end to end, and the shipped files are exactly what their sources assemble to."""

import pytest

from rgtools.catalog import MANIFESTS_DIR
from rgtools.instructions import InstructionRecord, write_records
from rgtools.instructions.assemble import AssembleConfig, assemble, assign_splits
from rgtools.testing import run_cli


@pytest.mark.parametrize("dataset", ["synthetic", "graspnet"])
def test_shipped_file_is_reproduced_by_assemble(tmp_path, dataset):
    out = tmp_path / "instructions.jsonl"
    assert run_cli(["-q", "instructions", "assemble", str(MANIFESTS_DIR / dataset / "texts.yaml"), "-o", str(out)]) == 0
    assert out.read_bytes() == (MANIFESTS_DIR / dataset / "instructions.jsonl").read_bytes()


def test_assign_splits_is_deterministic_and_per_target():
    recs = [InstructionRecord.create("synthetic", 0, None, "question", "implicit", f"Question number {i}?")
            for i in range(10)]
    a = assign_splits(recs, 0.2)
    b = assign_splits(list(reversed(recs)), 0.2)
    assert sorted((r.id, r.split) for r in a) == sorted((r.id, r.split) for r in b)
    assert sum(r.split == "test" for r in a) == 2
    assert assign_splits(recs[:1], 0.2)[0].split == "train"


def test_assemble_rejects_unknown_target(tmp_path):
    from rgtools.errors import DataError

    texts = tmp_path / "texts.yaml"
    texts.write_text('dataset: synthetic\nreviewer: a\ntime: "2026-01-01T00:00:00+00:00"\n'
                     'targets:\n  "0/spout":\n    questions: ["Where does it pour from?"]\n')
    with pytest.raises(DataError, match=r"texts\.yaml:5: target '0/spout': unknown"):
        assemble(AssembleConfig(texts=texts, out=tmp_path / "o.jsonl"))
    assert not (tmp_path / "o.jsonl").exists()
    texts.write_text("targets: [unclosed\n")
    with pytest.raises(DataError, match="malformed authoring file") as info:
        assemble(AssembleConfig(texts=texts, out=tmp_path / "o.jsonl"))
    assert "\n" not in str(info.value)


def test_validate_command(tmp_path, capsys):
    assert run_cli(["-q", "instructions", "validate", str(MANIFESTS_DIR / "synthetic" / "instructions.jsonl")]) == 0
    bad = tmp_path / "bad.jsonl"
    write_records(bad, [InstructionRecord.create("synthetic", 2, None, "instruction", "implicit",
                                                 "Hand me the kitchen-knife.", status="approved", reviewer="a")])
    capsys.readouterr()
    assert run_cli(["-q", "instructions", "validate", "--no-coverage", str(bad)]) == 1
    err = capsys.readouterr().err
    assert f"{bad}:1: implicit instruction names its target" in err


def test_merge_command_and_bad_input(tmp_path, capsys):
    out = tmp_path / "merged.jsonl"
    src = MANIFESTS_DIR / "synthetic" / "instructions.jsonl"
    assert run_cli(["-q", "instructions", "merge", str(src), "-o", str(out)]) == 0
    assert out.read_bytes() == src.read_bytes()
    assert (tmp_path / "merged.report.json").is_file()
    bad = tmp_path / "bad.jsonl"
    bad.write_text(src.read_text().splitlines()[0] + "\nnot json\n")
    out2 = tmp_path / "merged2.jsonl"
    capsys.readouterr()
    assert run_cli(["-q", "instructions", "merge", str(src), str(bad), "-o", str(out2)]) == 1
    err = capsys.readouterr().err
    assert f"{bad}:2:" in err and len(err.strip().splitlines()) == 1
    assert not out2.exists()


def test_generate_without_endpoint_is_one_line(tmp_path, capsys):
    pytest.importorskip("openai")
    code = run_cli(["-q", "instructions", "generate", "--base-url", "http://127.0.0.1:9/v1", "--model", "m",
                "--targets", "mug", "--out", str(tmp_path / "d.jsonl"), "--timeout", "5"])
    err = capsys.readouterr().err
    assert code == 1 and "no OpenAI-compatible endpoint answers at http://127.0.0.1:9/v1" in err
    assert len(err.strip().splitlines()) == 1


@pytest.mark.parametrize("command", ["generate", "describe", "assemble", "merge", "review", "validate"])
def test_help_has_examples(command, capsys):
    assert run_cli(["instructions", command, "--help"]) == 0
    out = capsys.readouterr().out
    assert "Examples" in out and f"rgtools instructions {command}" in out


def test_review_command(tmp_path, capsys):
    drafts = tmp_path / "drafts.jsonl"
    write_records(drafts, [InstructionRecord.create("synthetic", 2, None, "instruction", "implicit", t)
                           for t in ("Hand me the kitchen-knife.", "Bring me something sharp for the bread.")])
    out = tmp_path / "ann.jsonl"
    assert run_cli(["-q", "instructions", "review", str(drafts), "--reviewer", "ann", "--approve-valid",
                "-o", str(out)]) == 0
    assert "1 approved, 1 rejected, 0 left as drafts" in capsys.readouterr().out
    assert run_cli(["-q", "instructions", "review", str(drafts), "--reviewer", "", "-o", str(out)]) == 1

"""The generator against a loopback server that speaks the chat-completions API (no network)."""

import json

import pytest

from rgtools.instructions.client import (
    EndpointError,
    GenerateConfig,
    generate_descriptions,
    generate_instructions,
    parse_answer,
)
from rgtools.instructions.prompts import DEFAULT_DESCRIPTION_PROMPT, load_prompt
from rgtools.instructions.records import read_records
from rgtools.testing import FakeChatServer

pytest.importorskip("openai")


def good_answer(messages):
    tag = "part" if "Part description" in messages[1]["content"] else "object"
    return json.dumps({
        "questions": [f"Which {tag} would help me with chore number {i}?" for i in range(5)],
        "instructions": [f"Bring me what I need for chore number {i}." for i in range(5)],
    })


def FakeServer(reply):  # noqa: N802 (reads like the class it returns)
    """The loopback server (:class:`rgtools.testing.FakeChatServer`) answering ``reply(messages, body)``;
    a request for model ``missing`` gets an HTTP 404 like a real endpoint's."""

    def answer(body, n):
        if body["model"] == "missing":
            return ("error", 404, {"error": {"message": "model 'missing' not found\n(try another)",
                                             "type": "invalid_request_error"}})
        return reply(body["messages"], body)

    return FakeChatServer(answer)


def _cfg(tmp_path, base_url, **kw):
    kw.setdefault("targets", ("mug", "0/handle"))
    return GenerateConfig(base_url=base_url, model="test-model", out=tmp_path / "drafts.jsonl", **kw)


def test_generate_writes_drafts_and_replays_from_cache(tmp_path):
    with FakeServer(lambda messages, body: good_answer(messages)) as server:
        cfg = _cfg(tmp_path, server.base_url)
        result = generate_instructions(cfg)
        assert result.requests == 2 and not result.failures
        first = cfg.out.read_bytes()
        records = read_records(cfg.out)
        assert len(records) == 20
        assert {r.status for r in records} == {"draft"}
        assert {(r.object_id, r.part) for r in records} == {(0, None), (0, "handle")}
        assert sum(r.kind == "question" for r in records) == 10
        assert all("model=test-model" in r.note and "prompt=instructions@1" in r.note for r in records)
        body = server.requests[0]
        assert body["model"] == "test-model"
        assert body["response_format"]["type"] == "json_schema"
        assert body["seed"] == 0 and "temperature" in body
        assert "Target: mug" in body["messages"][1]["content"]
        saved = json.loads((tmp_path / "drafts.config.json").read_text())
        assert saved["model"] == "test-model" and saved["prompt_ref"] == "instructions@1" and "api_key" not in saved
        # Re-run: nothing is requested and the output is byte-identical.
        again = generate_instructions(cfg)
        assert again.requests == 0 and again.cached == 2
        assert len(server.requests) == 2
        assert cfg.out.read_bytes() == first
    # The cache alone is enough once the server is gone.
    assert generate_instructions(cfg).requests == 0
    assert cfg.out.read_bytes() == first


def test_invalid_answer_is_retried_with_the_error(tmp_path):
    answers = iter(["Sure! Here you go: {", json.dumps({"questions": ["only one?"], "instructions": []})])

    def reply(messages, body):
        return next(answers, None) or good_answer(messages)

    with FakeServer(reply) as server:
        cfg = _cfg(tmp_path, server.base_url, targets=("mug",))
        result = generate_instructions(cfg)
        assert result.requests == 3 and not result.failures
        assert len(read_records(cfg.out)) == 10
        retry = server.requests[1]["messages"]
        assert retry[-2]["role"] == "assistant" and "not valid" in retry[-1]["content"]
        # The whole conversation replays from the cache.
        assert generate_instructions(cfg).requests == 0


def test_target_without_a_valid_answer_is_reported(tmp_path):
    with FakeServer(lambda messages, body: "no JSON at all") as server:
        cfg = _cfg(tmp_path, server.base_url, targets=("mug",), max_attempts=2)
        result = generate_instructions(cfg)
        assert len(server.requests) == 2
        assert result.records == [] and len(result.failures) == 1
        assert "mug" in result.failures[0] and "not JSON" in result.failures[0]


def test_leaking_answer_is_noted_in_the_draft(tmp_path):
    def reply(messages, body):
        answer = json.loads(good_answer(messages))
        answer["instructions"][0] = "Bring me the coffee mug please."
        return json.dumps(answer)

    with FakeServer(reply) as server:
        cfg = _cfg(tmp_path, server.base_url, targets=("mug",), response_format="json_object")
        generate_instructions(cfg)
        assert server.requests[0]["response_format"] == {"type": "json_object"}
    noted = [r for r in read_records(cfg.out) if "names the target" in r.note]
    assert [r.text for r in noted] == ["Bring me the coffee mug please."]


def test_no_endpoint_gives_one_line_error(tmp_path):
    with FakeServer(lambda m, b: "") as server:
        url = server.base_url  # a port that was just open and is now closed
    cfg = _cfg(tmp_path, url, targets=("mug",), timeout_s=5)
    with pytest.raises(EndpointError) as info:
        generate_instructions(cfg)
    message = str(info.value)
    assert "\n" not in message and url in message and "no OpenAI-compatible endpoint" in message
    assert not cfg.out.exists()


def test_describe_writes_descriptions(tmp_path):
    def reply(messages, body):
        return "```json\n" + json.dumps({"description": "A thing used for testing descriptions.",
                                         "parts": {"handle": "The loop on the side."}}) + "\n```"

    with FakeServer(reply) as server:
        cfg = GenerateConfig(base_url=server.base_url, model="m", targets=("mug",), out=tmp_path / "d.json",
                             prompt=DEFAULT_DESCRIPTION_PROMPT)
        out = generate_descriptions(cfg)
    assert out["0"]["parts"]["handle"] == "The loop on the side."
    assert json.loads((tmp_path / "d.json").read_text()) == out


def test_generate_and_describe_commands_build_their_configs(tmp_path, monkeypatch):
    """Both commands take GenerateConfig's options; describe uses the description prompt and its own --out."""
    from rgtools.cli import main

    monkeypatch.chdir(tmp_path)

    def reply(messages, body):
        if "description" in json.dumps(body.get("response_format")):
            return json.dumps({"description": "A thing used for testing descriptions.",
                               "parts": {"handle": "The loop on the side."}})
        return good_answer(messages)

    with FakeServer(reply) as server:  # main() exits 1 on any error
        main(["-q", "instructions", "describe", "--base-url", server.base_url, "--model", "m", "--targets", "mug"])
        main(["-q", "instructions", "generate", "--base-url", server.base_url, "--model", "m",
              "--targets", "mug,0/handle", "--timeout", "30", "--seed", "7", "-o", "d.jsonl"])
    descriptions = json.loads((tmp_path / "descriptions.json").read_text())
    assert descriptions["0"]["parts"] == {"handle": "The loop on the side."}
    described = json.loads((tmp_path / "descriptions.config.json").read_text())
    assert described["prompt"] == str(DEFAULT_DESCRIPTION_PROMPT) and described["seed"] is None
    generated = json.loads((tmp_path / "d.config.json").read_text())
    assert generated["targets"] == ["mug", "0/handle"] and generated["timeout_s"] == 30.0
    assert generated["seed"] == 7 and generated["params"]["seed"] == 7
    assert {(r.object_id, r.part) for r in read_records(tmp_path / "d.jsonl")} == {(0, None), (0, "handle")}


def test_parse_answer_checks_the_schema():
    schema = load_prompt(DEFAULT_DESCRIPTION_PROMPT).response_schema
    with pytest.raises(ValueError, match="description"):
        parse_answer('{"parts": {}}', schema)
    assert parse_answer('{"description": "Twenty or more characters here.", "parts": {}}', schema)["parts"] == {}


@pytest.mark.parametrize("field, value, match", [("base_url", "localhost:8000", "--base-url"),
                                                 ("response_format", "xml", "--response-format"),
                                                 ("dataset", "ycb", "--dataset")])
def test_config_errors_name_the_option(tmp_path, field, value, match):
    from rgtools.errors import ConfigError

    kw = {"base_url": "http://127.0.0.1:1/v1", "model": "m", "out": tmp_path / "x.jsonl", field: value}
    with pytest.raises(ConfigError, match=match):
        generate_instructions(GenerateConfig(**kw))


def test_unknown_target_is_a_config_error(tmp_path):
    from rgtools.errors import ConfigError

    with pytest.raises(ConfigError, match="mug/spout"):
        generate_instructions(_cfg(tmp_path, "http://127.0.0.1:1/v1", targets=("mug/spout",)))


def test_part_prompt_carries_descriptions_and_banned_terms():
    from rgtools.instructions.client import prompt_variables
    from rgtools.instructions.prompts import DEFAULT_GENERATION_PROMPT
    from rgtools.instructions.targets import load_targets

    targets = load_targets("synthetic")
    variables = prompt_variables(targets, 12, "battery pack")
    assert variables["target_name"] == "power drill battery pack"
    assert {"battery pack", "battery", "drill", "power drill"} <= set(variables["banned"])
    assert "power drill" not in variables["distractors"] and "mug" in variables["distractors"]
    user = load_prompt(DEFAULT_GENERATION_PROMPT).messages(variables)[1]["content"]
    assert "Part description: The removable rechargeable block" in user
    assert "Other parts of this object: handle, chuck, body" in user
    assert "exactly 5 indirect questions" in user


def test_refused_request_is_one_line(tmp_path):
    with FakeServer(lambda m, b: good_answer(m)) as server:
        cfg = GenerateConfig(base_url=server.base_url, model="missing", targets=("mug",), out=tmp_path / "d.jsonl")
        with pytest.raises(EndpointError) as info:
            generate_instructions(cfg)
    message = str(info.value)
    assert "\n" not in message and "HTTP 404" in message and "'missing'" in message


def test_generate_review_merge_validate_loop(tmp_path):
    from rgtools.instructions import write_records
    from rgtools.instructions.merge import MergeConfig, merge_files
    from rgtools.instructions.validate import ValidateConfig, run_validation

    with FakeServer(lambda messages, body: good_answer(messages)) as server:
        cfg = _cfg(tmp_path, server.base_url, targets=("mug/handle",))
        generate_instructions(cfg)
    drafts = read_records(cfg.out)
    # Two reviewers: ann approves everything, bob rejects one question.
    ann = [r.with_(status="approved", reviewer="ann", time="2026-12-14T09:00:00+00:00") for r in drafts]
    bob = [r.with_(status="rejected" if i == 0 else "approved", reviewer="bob", time="2026-12-14T10:00:00+00:00")
           for i, r in enumerate(drafts)]
    write_records(tmp_path / "ann.jsonl", ann)
    write_records(tmp_path / "bob.jsonl", bob)
    result = merge_files(MergeConfig(inputs=(tmp_path / "ann.jsonl", tmp_path / "bob.jsonl"),
                                     out=tmp_path / "merged.jsonl"))
    assert len(result.records) == len(drafts) - 1 and len(result.status_conflicts) == 1
    report = run_validation(ValidateConfig(files=(tmp_path / "merged.jsonl",), coverage=False))
    assert report.ok, report.errors


def test_response_cache_appends_and_survives_a_torn_last_line(tmp_path):
    from rgtools.errors import DataError
    from rgtools.instructions.client import ResponseCache

    path = tmp_path / "cache.jsonl"
    cache = ResponseCache(path)
    cache.add({"key": "a", "response": "1"})
    first = path.read_bytes()
    cache.add({"key": "b", "response": "2"})
    assert path.read_bytes().startswith(first)  # appended, not rewritten
    with open(path, "ab") as f:
        f.write(b'{"key": "c", "resp')  # killed mid-write
    reopened = ResponseCache(path)
    assert sorted(reopened.entries) == ["a", "b"]
    reopened.add({"key": "c", "response": "3"})
    assert sorted(ResponseCache(path).entries) == ["a", "b", "c"]
    path.write_text('{"key": "a"}\nnot json\n{"key": "b"}\n')
    with pytest.raises(DataError, match="cache.jsonl:2"):
        ResponseCache(path)

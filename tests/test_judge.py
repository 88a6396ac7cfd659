"""``rgtools judge`` offline: a fake OpenAI-compatible server (vision answers and the judge) and a tiny
random LLaVA built from configs."""

import json

import cv2
import numpy as np
import pytest

from rgtools.errors import ConfigError, DataError
from rgtools.judge import JudgeConfig, JudgeError, read_items, run_judge
from rgtools.testing import FakeChatServer, run_cli

pytest.importorskip("openai")
pytest.importorskip("jsonschema")


def verdict(a=8, b=6):
    def s(v):
        return {"helpfulness": v, "relevance": v, "accuracy": v, "detail": v, "overall": v}
    return json.dumps({"assistant_1": s(a), "assistant_2": s(b), "explanation": "ok"})


class FakeServer(FakeChatServer):
    """:class:`rgtools.testing.FakeChatServer` (``reply(body, n)``), telling the judge's requests apart."""

    def judge_requests(self):
        return [r for r in self.requests if r["messages"][0]["role"] == "system"]


def reply_ok(body, n):
    if body["messages"][0]["role"] == "system":
        return verdict()
    return f"answer from {body['model']}"


@pytest.fixture
def items(tmp_path):
    cv2.imwrite(str(tmp_path / "a.png"), np.full((20, 30, 3), 90, np.uint8))
    cv2.imwrite(str(tmp_path / "b.png"), np.full((24, 24, 3), 200, np.uint8))
    doc = [{"id": "e0", "image": "a.png", "description": "a grey wall",
            "conversations": [{"from": "human", "value": "<image>\nWhat is it?"}, {"from": "gpt", "value": "A wall."},
                              {"from": "human", "value": "What colour?"}, {"from": "gpt", "value": "Grey."}]},
           {"id": "e1", "image": "b.png",
            "conversations": [{"from": "human", "value": "Describe the image.\n<image>"},
                              {"from": "gpt", "value": "A bright square."}]}]
    path = tmp_path / "items.json"
    path.write_text(json.dumps(doc))
    return path


def _cfg(tmp_path, items, url, **kw):
    kw.setdefault("model_a", "openai:vlm-a")
    kw.setdefault("model_b", "openai:vlm-b")
    kw.setdefault("out", str(tmp_path / "judge"))
    kw.setdefault("backoff", 0.0)
    kw.setdefault("timeout_s", 5.0)
    return JudgeConfig(items=str(items), judge_base_url=url, answer_base_url=url, judge_model="judge-4", **kw)


def test_read_items_turns_references_and_history(items):
    got = read_items(items)
    assert [i.id for i in got] == ["e0#0", "e0#1", "e1#0"]
    assert got[0].question == "What is it?" and got[0].reference == "a grey wall" and got[0].history == []
    assert got[1].history == [("What is it?", "A wall.")]
    assert got[2].reference == "A bright square." and got[2].question == "Describe the image."
    assert len(read_items(items, first_turn_only=True)) == 2


def test_judge_scores_report_and_replays_from_cache(tmp_path, items):
    with FakeServer(reply_ok) as server:
        result = run_judge(_cfg(tmp_path, items, server.url))
        n_requests = len(server.requests)
        # 3 items × (2 answers + 1 judgement)
        assert n_requests == 9 and len(server.judge_requests()) == 3
        vision = [r for r in server.requests if r["model"] == "vlm-a"]
        first = vision[0]["messages"][0]["content"]
        assert first[1]["image_url"]["url"].startswith("data:image/png;base64,")
        judge_prompt = server.judge_requests()[0]["messages"][1]["content"]
        assert "a grey wall" in judge_prompt and "answer from vlm-a" in judge_prompt and "answer from vlm-b" in judge_prompt
        assert result.scores["mean"]["A"]["overall"] == 8 and result.scores["mean"]["B"]["overall"] == 6
        assert result.scores["ratio_b_over_a"] == pytest.approx(0.75)
        md = result.report_md.read_text()
        assert "75.0 %" in md and "8.25/10" in md and "7.43/10" in md
        rows = [json.loads(line) for line in result.items_jsonl.read_text().splitlines()]
        assert len(rows) == 3 and rows[1]["answer_b"] == "answer from vlm-b"
        again = run_judge(_cfg(tmp_path, items, server.url))
        assert len(server.requests) == n_requests  # everything replayed from the cache
        assert again.scores["mean"] == result.scores["mean"]


def test_malformed_judgement_is_asked_again_then_named(tmp_path, items):
    def reply(body, n):
        if body["messages"][0]["role"] != "system":
            return "an answer"
        return "not json at all" if len(body["messages"]) == 2 else verdict(9, 3)

    with FakeServer(reply) as server:
        result = run_judge(_cfg(tmp_path, items, server.url))
        assert result.scores["mean"]["A"]["overall"] == 9
        retry = server.judge_requests()[1]["messages"]
        assert retry[-2]["content"] == "not json at all" and "not valid" in retry[-1]["content"]

    with FakeServer(lambda body, n: "an answer" if body["messages"][0]["role"] != "system" else '{"assistant_1": 3}') \
            as server:
        with pytest.raises(JudgeError, match=r"item e0#0: no valid judgement after 2 attempts"):
            run_judge(_cfg(tmp_path, items, server.url, max_attempts=2, out=str(tmp_path / "j2")))


def test_timeouts_are_retried_with_backoff_and_a_rerun_resumes(tmp_path, items):
    waits = []
    state = {"down": True}

    def reply(body, n):
        if body["messages"][0]["role"] == "system" and state["down"]:
            return ("sleep", 1.5, verdict())  # longer than the client's timeout
        return reply_ok(body, n)

    with FakeServer(reply) as server:
        cfg = _cfg(tmp_path, items, server.url, max_attempts=3, timeout_s=0.5, backoff=0.25)
        with pytest.raises(JudgeError, match=r"item e0#0: no valid judgement after 3 attempts"):
            run_judge(cfg, sleep=waits.append)
        assert waits == [0.25, 0.5]  # exponential backoff between the three attempts
        cache = (tmp_path / "judge" / "cache.jsonl").read_text().splitlines()
        assert len(cache) == 2  # both answers of the first item are kept
        state["down"] = False
        answered = len([r for r in server.requests if r["messages"][0]["role"] != "system"])
        result = run_judge(cfg, sleep=waits.append)
        assert result.scores["items"] == 3
        # the two cached answers were not asked again: 4 new answers for the other two items
        assert len([r for r in server.requests if r["messages"][0]["role"] != "system"]) == answered + 4


def test_bad_options_and_items(tmp_path, items):
    with pytest.raises(ConfigError, match="--model-a"):
        JudgeConfig(items=str(items), model_a="gpt", model_b="openai:x", judge_base_url="http://h/v1",
                    answer_base_url="http://h/v1").validate()
    with pytest.raises(ConfigError, match="--answer-base-url"):
        JudgeConfig(items=str(items), model_a="openai:a", model_b="openai:b", judge_base_url="http://h/v1").validate()
    with pytest.raises(ConfigError, match="folder not found"):
        JudgeConfig(items=str(items), model_a="llava:/nope", model_b="openai:b", judge_base_url="http://h/v1",
                    answer_base_url="http://h/v1").validate()
    (tmp_path / "bad.json").write_text(json.dumps([{"image": "a.png", "conversations": [
        {"from": "gpt", "value": "x"}, {"from": "human", "value": "y"}]}]))
    with pytest.raises(DataError, match="entry 0"):
        read_items(tmp_path / "bad.json")


def test_local_tiny_llava_answers_and_is_judged(tmp_path, items, tiny_llava):
    pytest.importorskip("peft")
    path, _ = tiny_llava
    with FakeServer(reply_ok) as server:
        cfg = _cfg(tmp_path, items, server.url, model_a=f"llava:{path}", max_new_tokens=4, first_turn_only=True)
        result = run_judge(cfg)
        rows = [json.loads(line) for line in result.items_jsonl.read_text().splitlines()]
        assert len(rows) == 2 and all(isinstance(r["answer_a"], str) for r in rows)
        prompt = server.judge_requests()[0]["messages"][1]["content"]
        assert rows[0]["answer_a"] in prompt and result.scores["items"] == 2
        before = len(server.requests)
        run_judge(cfg)  # the local answers come from the cache too
        assert len(server.requests) == before


@pytest.fixture(scope="module")
def tiny_llava(tmp_path_factory):
    """A random 2-layer LLaVA (CLIP 32 px / patch 8, Llama hidden 64) with a word-level tokenizer, saved."""
    pytest.importorskip("peft")
    pytest.importorskip("transformers")
    from rgtools.testing import tiny_llava as build

    words = ["What", "is", "it", "?", "colour", "Describe", "the", "image", ".", "a", "wall"]
    path = build(tmp_path_factory.mktemp("tiny_llava"), words)
    return path, None


def test_cli_judge(tmp_path, items, capsys):
    with FakeServer(reply_ok) as server:
        assert run_cli(["judge", "--items", items, "--model-a", "openai:a", "--model-b", "openai:b",
                        "--answer-base-url", server.url, "--judge-base-url", server.url, "--out", tmp_path / "o",
                        "--max-items", "1"]) == 0
    out = capsys.readouterr().out
    assert "75.0 %" in out and "1 items" in out

"""``rgtools judge``: the paper's visual-reasoning check — does fine-tuning keep LLaVA's visual reasoning?

The paper's appendix: for (image, question) pairs from LLaVA-Instruct-150k, the original LLaVA and the
fine-tuned model each answer; a text-only GPT-4 judge sees the question, the ground-truth description and
both answers and scores each for helpfulness, relevance, accuracy and level of detail, with an overall
score from 0 to 10 (the paper: original LLaVA-7B-v0 8.25/10, fine-tuned 7.43/10, a ratio of 90 %).

Usage::

    rgtools judge --items llava_instruct_eval.json --model-a llava:models/llava-7b \\
        --model-b run:runs/reasoning-llava --judge-base-url http://127.0.0.1:8000/v1 --judge-model gpt-4 \\
        --out runs/judge

**Items** (``--items``): LLaVA-Instruct JSON, ``[{"id", "image": "rel/path.jpg", "conversations":
[{"from": "human", "value": "<image>\\n…"}, {"from": "gpt", "value": "…"}, …]}, …]`` (image paths relative
to the JSON file, or to ``--image-root``). Every human turn is one item; its reference is the entry's
``"description"`` (or ``"caption"``) when present, else the ground-truth gpt answer of that turn. The
models under test see the earlier turns of the conversation (ground-truth answers) before the question.

**Models under test** (``--model-a``, ``--model-b``):

* ``llava:DIR``: a local ``LlavaForConditionalGeneration`` folder (LLaVA before fine-tuning);
* ``run:RUN``: a ``rgtools train --backend llava`` run folder (its LoRA on the base LLaVA named in the
  run's config: LLaVA after fine-tuning);
* ``openai:MODEL``: an OpenAI-compatible vision endpoint at ``--answer-base-url`` (the image as a
  base64 PNG data URL).

Answers are greedy (temperature 0), at most ``--max-new-tokens`` tokens.

**Judge**: a text-only chat model at ``--judge-base-url``; the prompt follows LLaVA's GPT-4 review
(system: "a helpful and precise assistant for checking the quality of the answer"), asking for JSON
``{"assistant_1": {helpfulness, relevance, accuracy, detail, overall}, "assistant_2": {…}, "explanation"}``,
each score 0–10. Both orders could be asked to cancel position bias (``--swap``: the mean of the two).

**Cache, retries, resume.** Every answer and judgement is stored as it arrives in the response cache of
``rgtools instructions generate`` (:class:`rgtools.instructions.client.ResponseCache`, default
``<out>/cache.jsonl``), keyed by the request (messages with the image's SHA-256, model, parameters). A
timeout or connection error is retried with exponential backoff (``--backoff`` × 2^attempt s); an answer
that is not valid JSON is asked again with the error appended; after ``--max-attempts`` the run stops with
one line naming the item, keeping everything answered so far; a re-run replays the cache and resumes.

Outputs in ``--out``: ``items.jsonl`` (question, reference, both answers and scores per item),
``scores.json`` and ``report.md`` (mean overall and per-criterion scores of each model, the ratio B / A,
and the paper's numbers for reference).
"""

from __future__ import annotations

import base64
import hashlib
import json
import logging
import re
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from pathlib import Path

from rgtools import progress
from rgtools.errors import ConfigError, DataError, RgtoolsError
from rgtools.fileio import write_json, write_text
from rgtools.instructions.client import (
    ChatFn,
    EndpointError,
    ResponseCache,
    cached_chat,
    cached_response,
    openai_chat,
    parse_answer,
)

log = logging.getLogger(__name__)

CRITERIA = ("helpfulness", "relevance", "accuracy", "detail", "overall")
#: The paper's appendix: GPT-4 judge, ground-truth descriptions as references.
PAPER_SCORES = {"LLaVA-7B-v0 (original)": 8.25, "Reasoning Grasping (fine-tuned)": 7.43}

JUDGE_SYSTEM = "You are a helpful and precise assistant for checking the quality of the answer."
JUDGE_TEMPLATE = """[Context]
{reference}

[Question]
{question}

[Assistant 1]
{answer_1}
[End of Assistant 1]

[Assistant 2]
{answer_2}
[End of Assistant 2]

[System]
We would like to request your feedback on the performance of two AI assistants in response to the user \
question displayed above. The user asks the question on observing an image; you cannot see the image, but \
the context above is a ground-truth description of it (or the reference answer).
Please rate the helpfulness, relevance, accuracy and level of detail of each response, each on a scale of \
0 to 10, where a higher score indicates better performance, and an overall score from 0 to 10.
Avoid any bias from the order in which the responses were presented or from their length.
Reply with JSON only: {{"assistant_1": {{"helpfulness": s, "relevance": s, "accuracy": s, "detail": s, \
"overall": s}}, "assistant_2": {{...the same keys...}}, "explanation": "one or two sentences"}}."""

_SCORES = {"type": "object", "required": list(CRITERIA),
           "properties": {c: {"type": "number", "minimum": 0, "maximum": 10} for c in CRITERIA}}
JUDGE_SCHEMA = {"type": "object", "required": ["assistant_1", "assistant_2"],
                "properties": {"assistant_1": _SCORES, "assistant_2": _SCORES, "explanation": {"type": "string"}}}


class JudgeError(RgtoolsError):
    """An item could not be answered or judged after every retry."""


@dataclass
class JudgeConfig:
    """Options of ``rgtools judge``."""

    items: str = ""
    """LLaVA-Instruct JSON of (image, conversation) entries."""
    model_a: str = ""
    """First model under test: llava:DIR, run:RUN or openai:MODEL."""
    model_b: str = ""
    """Second model under test (same forms)."""
    judge_base_url: str = ""
    """OpenAI-compatible endpoint of the text-only judge."""
    judge_model: str = "gpt-4"
    """The judge's model name."""
    answer_base_url: str = ""
    """Endpoint of openai:MODEL models under test."""
    out: str = "runs/judge"
    """Output folder."""
    cache: str = ""
    """Response cache (default: cache.jsonl in --out)."""
    image_root: str = ""
    """Folder of the images (default: beside --items)."""
    max_items: int = 0
    """Judge at most this many items (0: all)."""
    first_turn_only: bool = False
    """Only the first question of each entry."""
    max_new_tokens: int = 256
    """Longest answer of a local LLaVA."""
    swap: bool = False
    """Also judge with the answers swapped; average both."""
    max_attempts: int = 4
    """Requests per answer or judgement before giving up."""
    backoff: float = 2.0
    """First retry delay in seconds (doubles each retry)."""
    timeout_s: float = 120.0
    """Per-request timeout in seconds."""
    api_key: str | None = None
    """API key (default $OPENAI_API_KEY)."""
    device: str = "auto"
    """Device of local LLaVA models: auto, cpu or cuda."""

    def validate(self) -> JudgeConfig:
        if not self.items or not Path(self.items).is_file():
            raise ConfigError(f"--items {self.items or '(missing)'}: expected a LLaVA-Instruct JSON file")
        for opt, spec in (("--model-a", self.model_a), ("--model-b", self.model_b)):
            kind, _, rest = spec.partition(":")
            if kind not in ("llava", "run", "openai") or not rest:
                raise ConfigError(f"{opt}: expected llava:DIR, run:RUN or openai:MODEL, got {spec!r}")
            if kind == "openai" and not self.answer_base_url:
                raise ConfigError(f"{opt} {spec}: openai:MODEL needs --answer-base-url")
            if kind in ("llava", "run") and not Path(rest).is_dir():
                raise ConfigError(f"{opt} {spec}: folder not found")
        for opt, url in (("--judge-base-url", self.judge_base_url), ("--answer-base-url", self.answer_base_url)):
            if url and not re.match(r"^https?://", url):
                raise ConfigError(f"{opt}: expected an http(s) URL such as http://127.0.0.1:8000/v1, got {url!r}")
        if not self.judge_base_url:
            raise ConfigError("--judge-base-url: the judge's OpenAI-compatible endpoint is required")
        if self.max_attempts < 1 or self.backoff < 0:
            raise ConfigError(f"--max-attempts must be ≥ 1 and --backoff ≥ 0, got {self.max_attempts}, {self.backoff}")
        return self

    @property
    def cache_path(self) -> Path:
        return Path(self.cache) if self.cache else Path(self.out) / "cache.jsonl"


@dataclass
class Item:
    """One question about one image."""

    id: str
    image: Path
    question: str
    reference: str
    history: list[tuple[str, str]] = field(default_factory=list)
    """Earlier (question, ground-truth answer) turns of the conversation."""


@dataclass
class JudgeResult:
    scores: dict
    out_dir: Path
    report_md: Path
    items_jsonl: Path


def _strip_image_tag(text: str) -> str:
    return text.replace("<image>", "").strip()


def read_items(path: str | Path, image_root: str | Path | None = None, *, first_turn_only: bool = False
               ) -> list[Item]:
    """LLaVA-Instruct JSON → one :class:`Item` per human turn (see the module docstring)."""
    path = Path(path)
    root = Path(image_root) if image_root else path.parent
    try:
        doc = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError) as exc:
        raise DataError(path, f"expected a JSON list of LLaVA-Instruct entries ({exc})") from exc
    if not isinstance(doc, list):
        raise DataError(path, f"expected a JSON list of entries, got {type(doc).__name__}")
    items = []
    for n, entry in enumerate(doc):
        if not isinstance(entry, dict) or not entry.get("image") or not isinstance(entry.get("conversations"), list):
            raise DataError(path, f"entry {n}: needs \"image\" and a \"conversations\" list")
        eid = str(entry.get("id", n))
        conv = entry["conversations"]
        description = entry.get("description") or entry.get("caption")
        history: list[tuple[str, str]] = []
        for t in range(0, len(conv) - 1, 2):
            human, gpt = conv[t], conv[t + 1]
            if not (isinstance(human, dict) and isinstance(gpt, dict)) or human.get("from") != "human" \
                    or gpt.get("from") != "gpt":
                raise DataError(path, f"entry {n} ({eid}), turn {t}: expected alternating human / gpt turns")
            question, answer = _strip_image_tag(str(human.get("value", ""))), str(gpt.get("value", ""))
            items.append(Item(f"{eid}#{t // 2}", root / entry["image"], question, description or answer,
                              list(history)))
            history.append((question, answer))
            if first_turn_only:
                break
    if not items:
        raise DataError(path, "no human / gpt turns found")
    return items


def _sha_file(path: Path) -> str:
    try:
        return hashlib.sha256(path.read_bytes()).hexdigest()
    except OSError as exc:
        raise DataError(path, f"image not readable ({exc})") from exc


def with_retries(call: Callable[[], str], what: str, *, max_attempts: int, backoff: float,
                 sleep: Callable[[float], None] = time.sleep) -> str:
    """``call()`` until it returns; an :class:`EndpointError` (timeout, connection, refusal) is retried
    after ``backoff · 2^attempt`` seconds; after ``max_attempts`` a :class:`JudgeError` names ``what``."""
    error = ""
    for attempt in range(max_attempts):
        try:
            return call()
        except EndpointError as exc:
            error = str(exc)
            log.warning("%s: attempt %d of %d failed (%s)", what, attempt + 1, max_attempts, error)
            if attempt + 1 < max_attempts:
                sleep(backoff * 2 ** attempt)
    raise JudgeError(f"{what}: no answer after {max_attempts} attempts ({error}); the answers so far are cached, "
                     "re-run to resume")


def cached_text(cache: ResponseCache, request: dict, model: str, params: dict, produce: Callable[[], str],
                what: str) -> str:
    """A free-text response from the cache, else from ``produce()`` (then cached at once)."""
    return cached_response(cache, [request], model, params, None, produce, prompt=what)["response"]


# ---------------------------------------------------------------------------------------------------
# models under test


class OpenAIAnswerer:
    """A model under test behind an OpenAI-compatible vision endpoint."""

    def __init__(self, model: str, chat: ChatFn):
        self.name, self.model, self.chat = f"openai:{model}", model, chat

    def messages(self, item: Item) -> list[dict]:
        data = base64.b64encode(_png_bytes(item.image)).decode("ascii")
        image = {"type": "image_url", "image_url": {"url": f"data:image/png;base64,{data}"}}
        msgs: list[dict] = []
        for i, (q, a) in enumerate(item.history):
            content = [{"type": "text", "text": q}, image] if i == 0 else q
            msgs += [{"role": "user", "content": content}, {"role": "assistant", "content": a}]
        first = not item.history
        msgs.append({"role": "user", "content": [{"type": "text", "text": item.question}, image] if first
                     else item.question})
        return msgs

    def answer(self, item: Item) -> str:
        return self.chat(self.messages(item), self.model, {"temperature": 0}, None)


class LlavaAnswerer:
    """A local LLaVA (``llava:DIR``, a fresh zero-initialised LoRA: the base model's answers) or a
    ``rgtools train --backend llava`` run (``run:RUN``: its trained LoRA), answering greedily."""

    def __init__(self, spec: str, *, device: str = "auto", max_new_tokens: int = 256):
        from rgtools.train import load_model, pick_device

        kind, _, path = spec.partition(":")
        self.name = spec
        self.device = pick_device(device)
        if kind == "run":
            model, doc = load_model(path, self.device)
            if doc["model"].get("backend") != "llava":
                raise ConfigError(f"{spec}: the run's reasoning backend is {doc['model'].get('backend')!r}, not llava")
            self.reasoner = model.reasoner
        else:
            from rgtools.models.config import ModelConfig
            from rgtools.models.llava import LlavaReasoner

            self.reasoner = LlavaReasoner.from_pretrained(path, ModelConfig(name="reasoning-grconvnet", backend="llava",
                                                                             llava_path=path)).to(self.device)
        self.reasoner.eval()
        self.max_new_tokens = max_new_tokens

    def prompt_ids(self, item: Item) -> list[int]:
        from rgtools.models.llava import IMAGE_TOKEN

        r = self.reasoner
        eos = r.tokenizer.eos_token or ""
        text = ""
        for i, (q, a) in enumerate([*item.history, (item.question, None)]):
            text += f"USER: {IMAGE_TOKEN}\n{q} ASSISTANT:" if i == 0 else f"USER: {q} ASSISTANT:"
            if a is not None:
                text += f" {a}{eos}"
        out: list[int] = []
        for t in r.tokenizer(text, add_special_tokens=True)["input_ids"]:
            out.extend([r.image_id] * r.num_image_tokens if t == r.image_id else [t])
        return out

    def answer(self, item: Item) -> str:
        import torch

        r = self.reasoner
        ids, att = r._pad([self.prompt_ids(item)], left=True)
        rgb = torch.from_numpy(_read_rgb(item.image).transpose(2, 0, 1).copy())[None].float().div(255.0)
        with torch.no_grad():
            seq = r.model.generate(input_ids=ids, attention_mask=att, pixel_values=r.pixel_values(rgb.to(ids.device)),
                                   max_new_tokens=self.max_new_tokens, do_sample=False, pad_token_id=r.pad_id,
                                   eos_token_id=r.eos_id)
        return r.tokenizer.decode(seq[0, ids.shape[1]:].tolist(), skip_special_tokens=True).strip()


def _read_rgb(path: Path):
    import cv2

    img = cv2.imread(str(path), cv2.IMREAD_COLOR)
    if img is None:
        raise DataError(path, "image not readable")
    return cv2.cvtColor(img, cv2.COLOR_BGR2RGB)


def _png_bytes(path: Path) -> bytes:
    import cv2

    ok, buf = cv2.imencode(".png", cv2.cvtColor(_read_rgb(path), cv2.COLOR_RGB2BGR))
    if not ok:
        raise DataError(path, "could not encode the image as PNG")
    return buf.tobytes()


def make_answerer(spec: str, cfg: JudgeConfig, chat_for: Callable[[str], ChatFn]):
    kind, _, rest = spec.partition(":")
    if kind == "openai":
        return OpenAIAnswerer(rest, chat_for(cfg.answer_base_url))
    return LlavaAnswerer(spec, device=cfg.device, max_new_tokens=cfg.max_new_tokens)


# ---------------------------------------------------------------------------------------------------
# the judge


def judge_messages(item: Item, answer_1: str, answer_2: str) -> list[dict]:
    return [{"role": "system", "content": JUDGE_SYSTEM},
            {"role": "user", "content": JUDGE_TEMPLATE.format(reference=item.reference, question=item.question,
                                                              answer_1=answer_1, answer_2=answer_2)}]


def ask_judge(chat: ChatFn | None, cache: ResponseCache, messages: list[dict], model: str, what: str, *,
              max_attempts: int, backoff: float, sleep: Callable[[float], None] = time.sleep) -> dict:
    """A valid judgement (JUDGE_SCHEMA): cache first; an endpoint error is retried with backoff, an invalid
    answer is asked again with the error appended (its own cache key); :class:`JudgeError` at the end."""
    params = {"temperature": 0}
    fmt = {"type": "json_object"}
    error = ""
    for attempt in range(max_attempts):
        try:
            entry = cached_chat(cache, chat, messages, model, params, fmt, prompt="judge", attempt=attempt,
                                offline=JudgeError(f"{what}: no cached judgement and no endpoint to ask"))
        except EndpointError as exc:
            error = str(exc)
            log.warning("%s: judge attempt %d of %d failed (%s)", what, attempt + 1, max_attempts, error)
            if attempt + 1 < max_attempts:
                sleep(backoff * 2 ** attempt)
            continue
        try:
            return parse_answer(entry["response"], JUDGE_SCHEMA)
        except ValueError as exc:
            error = f"invalid judgement: {exc}"
            log.warning("%s: %s", what, error)
            messages = [*messages, {"role": "assistant", "content": entry["response"]},
                        {"role": "user", "content": f"That reply is not valid ({exc}). Reply again with the JSON "
                                                    "object only, every score a number from 0 to 10."}]
    raise JudgeError(f"{what}: no valid judgement after {max_attempts} attempts ({error}); the results so far are "
                     "cached, re-run to resume")


def run_judge(cfg: JudgeConfig, *, chat_for: Callable[[str], ChatFn] | None = None,
              sleep: Callable[[float], None] = time.sleep) -> JudgeResult:
    """Answer every item with both models, judge each pair, write the report (see the module docstring).

    ``chat_for(base_url)`` builds the chat function of an endpoint (default :func:`openai_chat`)."""
    cfg.validate()
    out = Path(cfg.out)
    out.mkdir(parents=True, exist_ok=True)
    if chat_for is None:
        def chat_for(url: str) -> ChatFn:
            return openai_chat(url, cfg.api_key, cfg.timeout_s)
    items = read_items(cfg.items, cfg.image_root or None, first_turn_only=cfg.first_turn_only)
    if cfg.max_items:
        items = items[: cfg.max_items]
    cache = ResponseCache(cfg.cache_path)
    answerers = {}
    judge_chat = chat_for(cfg.judge_base_url)
    rows = []
    with progress.bar(len(items), "judge", unit="item") as bar:
        for item in items:
            image_sha = _sha_file(item.image)
            answers = []
            for slot, spec in (("A", cfg.model_a), ("B", cfg.model_b)):
                request = {"image_sha256": image_sha, "question": item.question, "history": item.history,
                           "max_new_tokens": cfg.max_new_tokens}
                what = f"item {item.id}, model {slot} ({spec})"

                def produce(spec=spec, what=what, item=item) -> str:
                    if spec not in answerers:  # load a local LLaVA only when something is not cached
                        answerers[spec] = make_answerer(spec, cfg, chat_for)
                    return with_retries(lambda: answerers[spec].answer(item), what,
                                        max_attempts=cfg.max_attempts, backoff=cfg.backoff, sleep=sleep)

                answers.append(cached_text(cache, request, f"answer:{spec}", {"temperature": 0}, produce, what))
            verdicts = [ask_judge(judge_chat, cache, judge_messages(item, answers[0], answers[1]), cfg.judge_model,
                                  f"item {item.id}", max_attempts=cfg.max_attempts, backoff=cfg.backoff, sleep=sleep)]
            if cfg.swap:
                swapped = ask_judge(judge_chat, cache, judge_messages(item, answers[1], answers[0]), cfg.judge_model,
                                    f"item {item.id} (swapped)", max_attempts=cfg.max_attempts, backoff=cfg.backoff,
                                    sleep=sleep)
                verdicts.append({"assistant_1": swapped["assistant_2"], "assistant_2": swapped["assistant_1"]})
            score = {slot: {c: sum(float(v[key][c]) for v in verdicts) / len(verdicts) for c in CRITERIA}
                     for slot, key in (("A", "assistant_1"), ("B", "assistant_2"))}
            rows.append({"id": item.id, "image": str(item.image), "question": item.question,
                         "reference": item.reference, "answer_a": answers[0], "answer_b": answers[1],
                         "scores": score, "explanation": verdicts[0].get("explanation", "")})
            bar.update()
    scores = summarise(rows, cfg)
    items_path = out / "items.jsonl"
    write_text(items_path, "".join(json.dumps(r, ensure_ascii=False) + "\n" for r in rows))
    write_json(out / "scores.json", scores)
    report = out / "report.md"
    write_text(report, report_markdown(scores))
    return JudgeResult(scores=scores, out_dir=out, report_md=report, items_jsonl=items_path)


def summarise(rows: list[dict], cfg: JudgeConfig) -> dict:
    """Mean scores per model and criterion, and the ratio B / A of the mean overall scores."""
    n = len(rows)
    means = {slot: {c: sum(r["scores"][slot][c] for r in rows) / n for c in CRITERIA} for slot in ("A", "B")}
    a, b = means["A"]["overall"], means["B"]["overall"]
    settings = {k: v for k, v in asdict(cfg).items() if k != "api_key"}
    return {"items": n, "model_a": cfg.model_a, "model_b": cfg.model_b, "judge": cfg.judge_model,
            "mean": means, "ratio_b_over_a": (b / a) if a else None, "paper": PAPER_SCORES, "settings": settings}


def report_markdown(scores: dict) -> str:
    head = "| model | " + " | ".join(CRITERIA) + " |\n| --- |" + " ---: |" * len(CRITERIA) + "\n"
    lines = [f"| A: `{scores['model_a']}` | " + " | ".join(f"{scores['mean']['A'][c]:.2f}" for c in CRITERIA) + " |",
             f"| B: `{scores['model_b']}` | " + " | ".join(f"{scores['mean']['B'][c]:.2f}" for c in CRITERIA) + " |"]
    ratio = scores["ratio_b_over_a"]
    paper = PAPER_SCORES
    p_a, p_b = paper["LLaVA-7B-v0 (original)"], paper["Reasoning Grasping (fine-tuned)"]
    return (f"Visual-reasoning judge ({scores['judge']}, text only, against the reference descriptions), "
            f"{scores['items']} items, scores 0–10.\n\n" + head + "\n".join(lines)
            + f"\n\nOverall B / A: {'–' if ratio is None else f'{100 * ratio:.1f} %'}.\n\n"
            f"The paper (GPT-4 judge): original LLaVA-7B-v0 {p_a:.2f}/10, fine-tuned model {p_b:.2f}/10 "
            f"({100 * p_b / p_a:.1f} %).\n")

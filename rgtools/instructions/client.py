"""Generation with any OpenAI-compatible chat endpoint, with a replayable JSONL response cache.

Works with a hosted API or a local server: vLLM (``vllm serve MODEL``, ``http://127.0.0.1:8000/v1``),
llama.cpp (``llama-server``, ``:8080/v1``) or Ollama (``http://127.0.0.1:11434/v1``). The ``openai`` package is
the ``llm`` extra.

**Cache.** Every response, valid or not, is stored as one JSONL line keyed by the SHA-256 of
``(prompt hash, model, parameters)``, where the prompt hash covers the rendered messages (so a retry, which adds
the failed answer and the error to the conversation, has its own key). A re-run replays the same conversation
from the cache without a request: re-runs are free and give identical output. ``seed`` alone gives only
best-effort determinism on most servers, which is why responses are cached.

**Validation.** An answer must parse as JSON (a surrounding Markdown code fence is tolerated) and match the
prompt's ``response_schema``; otherwise the model is asked again, up to ``max_attempts`` times, and a target
that never gets a valid answer is reported in :attr:`GenerateResult.failures`.
"""

from __future__ import annotations

import hashlib
import json
import logging
import os
import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from datetime import UTC, datetime
from pathlib import Path

from rgtools import progress
from rgtools.errors import ConfigError, DataError, RgtoolsError
from rgtools.fileio import write_json, write_text
from rgtools.instructions.lexicon import TermMatcher
from rgtools.instructions.prompts import (
    DEFAULT_DESCRIPTION_PROMPT,
    DEFAULT_GENERATION_PROMPT,
    PromptTemplate,
    load_prompt,
)
from rgtools.instructions.records import DATASETS, InstructionRecord, write_records
from rgtools.instructions.targets import DatasetTargets, load_targets

log = logging.getLogger(__name__)

RESPONSE_FORMATS = ("json_schema", "json_object", "none")

#: ``chat(messages, model, params, response_format) -> response text``
ChatFn = Callable[[list[dict], str, dict, dict | None], str]


class EndpointError(RgtoolsError):
    """No OpenAI-compatible endpoint answered, or it refused the request."""


def _sha256(obj) -> str:
    return hashlib.sha256(json.dumps(obj, sort_keys=True, ensure_ascii=False).encode("utf-8")).hexdigest()


class ResponseCache:
    """An append-only JSONL file of responses keyed by :func:`cache_key`.

    Each :meth:`add` appends one line and flushes it to disk, so a long run that is killed keeps every
    answer it paid for; a torn last line (a kill mid-write) is dropped on the next open, any other
    malformed line is an error naming the file and line. A key added twice keeps its last entry.
    """

    def __init__(self, path: str | Path | None):
        self.path = Path(path) if path else None
        self.entries: dict[str, dict] = {}
        if self.path is None or not self.path.is_file():
            return
        try:
            text = self.path.read_bytes().decode("utf-8")
        except UnicodeDecodeError as exc:
            raise DataError(self.path, f"not UTF-8 text ({exc.reason} at byte {exc.start})") from exc
        lines = text.split("\n")
        for lineno, line in enumerate(lines, start=1):
            if not line.strip():
                continue
            try:
                entry = json.loads(line)
                self.entries[entry["key"]] = entry
            except (json.JSONDecodeError, KeyError, TypeError) as exc:
                if lineno == len(lines):  # no newline after it: the write of this entry was cut short
                    continue
                raise DataError(f"{self.path}:{lineno}", f"not a cache entry ({exc})") from exc
        if not text.endswith("\n") and text:
            # drop the torn tail so that the next append starts a fresh line
            write_text(self.path, "".join(json.dumps(e, sort_keys=True, ensure_ascii=False) + "\n"
                                          for e in self.entries.values()))

    def get(self, key: str) -> dict | None:
        return self.entries.get(key)

    def add(self, entry: dict) -> None:
        self.entries[entry["key"]] = entry
        if self.path is not None:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            with open(self.path, "a", encoding="utf-8") as f:
                f.write(json.dumps(entry, sort_keys=True, ensure_ascii=False) + "\n")
                f.flush()
                os.fsync(f.fileno())


def cache_key(messages: list[dict], model: str, params: dict, response_format: dict | None) -> tuple[str, str]:
    """``(key, prompt_sha256)``: the cache key of one request and the hash of its rendered messages."""
    prompt_sha = _sha256(messages)
    return _sha256({"prompt_sha256": prompt_sha, "model": model, "params": params,
                    "response_format": response_format}), prompt_sha


def cached_response(cache: ResponseCache, messages: list[dict], model: str, params: dict, fmt: dict | None,
                    produce: Callable[[], str], *, prompt: str, attempt: int = 0, **extra: str) -> dict:
    """The cache entry of one request: the stored one, else a new one with ``produce()``'s text, stored at once.

    An entry: ``key``, ``prompt`` (what was asked), ``prompt_sha256``, ``model``, ``params``,
    ``response_format``, ``attempt``, ``response``, ``time``, plus ``extra``.
    """
    key, prompt_sha = cache_key(messages, model, params, fmt)
    entry = cache.get(key)
    if entry is None:
        entry = {"key": key, "prompt": prompt, **extra, "prompt_sha256": prompt_sha, "model": model,
                 "params": params, "response_format": fmt, "attempt": attempt, "response": produce(),
                 "time": datetime.now(UTC).isoformat(timespec="seconds")}
        cache.add(entry)
    return entry


def cached_chat(cache: ResponseCache, chat: ChatFn | None, messages: list[dict], model: str, params: dict,
                fmt: dict | None, *, prompt: str, attempt: int, offline: RgtoolsError, **extra: str) -> dict:
    """:func:`cached_response` of a chat request; ``offline`` is raised when it is not cached and ``chat`` is None."""
    def ask() -> str:
        if chat is None:
            raise offline
        return chat(messages, model, params, fmt)

    return cached_response(cache, messages, model, params, fmt, ask, prompt=prompt, attempt=attempt, **extra)


def openai_chat(base_url: str, api_key: str | None = None, timeout_s: float = 120.0,
                http_client=None) -> ChatFn:
    """A :data:`ChatFn` backed by ``openai.OpenAI`` (the ``llm`` extra); errors become one-line messages."""
    from rgtools._optional import require

    openai = require("openai")
    client = openai.OpenAI(base_url=base_url, api_key=api_key or os.environ.get("OPENAI_API_KEY") or "EMPTY",
                           timeout=timeout_s, max_retries=0, http_client=http_client)

    def chat(messages: list[dict], model: str, params: dict, response_format: dict | None) -> str:
        kwargs = {k: v for k, v in params.items() if v is not None}
        if response_format is not None:
            kwargs["response_format"] = response_format
        try:
            response = client.chat.completions.create(model=model, messages=messages, **kwargs)
        except openai.APIConnectionError as exc:
            raise EndpointError(f"no OpenAI-compatible endpoint answers at {base_url} ({exc}); start a server "
                                "(e.g. `vllm serve MODEL`, `llama-server`, `ollama serve`) or fix --base-url") from exc
        except openai.APIStatusError as exc:
            detail = " ".join(str(exc).split())[:300]
            raise EndpointError(f"{base_url} refused the request for model {model!r} "
                                f"(HTTP {exc.status_code}: {detail})") from exc
        if not response.choices:
            return ""
        return response.choices[0].message.content or ""

    return chat


def parse_answer(text: str, schema: dict) -> dict:
    """Decode a JSON answer (a Markdown code fence around it is allowed) and check it against ``schema``.

    Raises ``ValueError`` with a short reason when it is not valid.
    """
    import jsonschema

    body = text.strip()
    fence = re.match(r"^```(?:json)?\s*(.*?)\s*```$", body, flags=re.S)
    if fence:
        body = fence.group(1)
    try:
        answer = json.loads(body)
    except json.JSONDecodeError as exc:
        raise ValueError(f"not JSON ({exc.msg} at line {exc.lineno} column {exc.colno})") from exc
    errors = sorted(jsonschema.Draft202012Validator(schema).iter_errors(answer), key=lambda e: list(e.path))
    if errors:
        where = "/".join(str(p) for p in errors[0].absolute_path) or "answer"
        raise ValueError(f"{where}: {errors[0].message}")
    return answer


@dataclass(frozen=True)
class Exchange:
    """The outcome of one prompt: the valid answer (or None), and the cache entries it used."""

    answer: dict | None
    entries: list[dict]
    error: str = ""


def ask_json(chat: ChatFn | None, cache: ResponseCache, prompt: PromptTemplate, variables: dict, model: str,
             params: dict, response_format: str = "json_schema", max_attempts: int = 3) -> Exchange:
    """Ask ``prompt`` with ``variables`` until the answer matches its schema (cache first, then ``chat``)."""
    if response_format == "json_schema":
        fmt = {"type": "json_schema", "json_schema": {"name": prompt.id, "schema": prompt.response_schema}}
    elif response_format == "json_object":
        fmt = {"type": "json_object"}
    else:
        fmt = None
    messages = prompt.messages(variables)
    entries: list[dict] = []
    error = ""
    for attempt in range(max_attempts):
        entry = cached_chat(cache, chat, messages, model, params, fmt, prompt=prompt.ref, attempt=attempt,
                            offline=EndpointError(f"no cached response for {prompt.ref} and no endpoint to ask"),
                            prompt_file_sha256=prompt.sha256)
        entries.append(entry)
        try:
            return Exchange(parse_answer(entry["response"], prompt.response_schema), entries)
        except ValueError as exc:
            error = str(exc)
            log.warning("%s answer %d did not match the schema: %s", prompt.ref, attempt + 1, error)
            messages = [*messages, {"role": "assistant", "content": entry["response"]},
                        {"role": "user", "content": f"That answer is not valid ({error}). Reply again with JSON "
                                                    "only, matching the schema exactly."}]
    return Exchange(None, entries, error)


@dataclass(frozen=True)
class GenerateConfig:
    """Options of ``rgtools instructions generate``."""

    base_url: str
    """OpenAI-compatible endpoint, e.g. http://127.0.0.1:8000/v1 (vLLM), :8080/v1 (llama.cpp), :11434/v1 (Ollama)."""
    model: str
    """Model name as the endpoint knows it."""
    dataset: str = "synthetic"
    """Catalog and lexicon to use: synthetic or graspnet."""
    targets: tuple[str, ...] = ()
    """Targets as ID, ID/part, name or name/part; repeat the option or separate them by commas. Default: all."""
    out: Path = Path("instructions.draft.jsonl")
    """Draft JSONL (records with status draft) to write."""
    cache: Path | None = None
    """Response cache JSONL (default: OUT.cache.jsonl); re-runs replay it."""
    prompt: Path = DEFAULT_GENERATION_PROMPT
    """Prompt YAML (Jinja2 messages and the answer's response schema)."""
    catalog: Path | None = None
    """Catalog JSON with the descriptions (default: the bundled one of the dataset)."""
    api_key: str | None = None
    """API key (default: $OPENAI_API_KEY, else EMPTY for local servers)."""
    temperature: float | None = None
    """Override the prompt's temperature."""
    seed: int | None = None
    """Override the prompt's seed."""
    response_format: str = "json_schema"
    """json_schema (structured output), json_object, or none for servers without either."""
    max_attempts: int = 3
    """Requests per target before it is reported as failed."""
    timeout_s: float = 120.0
    """Per-request timeout in seconds."""

    def validate(self) -> None:
        if self.dataset not in DATASETS:
            raise ConfigError(f"--dataset: expected one of {', '.join(DATASETS)}, found {self.dataset!r}")
        if self.response_format not in RESPONSE_FORMATS:
            raise ConfigError(f"--response-format: expected one of {', '.join(RESPONSE_FORMATS)}, "
                              f"found {self.response_format!r}")
        if self.max_attempts < 1:
            raise ConfigError(f"--max-attempts: expected at least 1, found {self.max_attempts}")
        if not re.match(r"^https?://", self.base_url):
            raise ConfigError(f"--base-url: expected an http(s) URL such as http://127.0.0.1:8000/v1, "
                              f"found {self.base_url!r}")
        if not self.model:
            raise ConfigError("--model: a model name is required")

    @property
    def config_path(self) -> Path:
        """Where the run's configuration is saved: ``<out>.config.json``."""
        return self.out.with_name(self.out.name.removesuffix(".jsonl").removesuffix(".json") + ".config.json")

    def to_json(self, prompt: PromptTemplate) -> dict:
        """The configuration as saved beside the output (API key left out), with versions."""
        from rgtools import __version__

        doc = {k: (str(v) if isinstance(v, Path) else list(v) if isinstance(v, tuple) else v)
               for k, v in self.__dict__.items() if k != "api_key"}
        doc.update(cache=str(self.cache_path), prompt_ref=prompt.ref, prompt_sha256=prompt.sha256,
                   params=self.params(prompt), rgtools_version=__version__)
        return doc

    @property
    def cache_path(self) -> Path:
        return self.cache or self.out.with_name(self.out.name.removesuffix(".jsonl") + ".cache.jsonl")

    def params(self, prompt: PromptTemplate) -> dict:
        params = dict(prompt.params)
        if self.temperature is not None:
            params["temperature"] = self.temperature
        if self.seed is not None:
            params["seed"] = self.seed
        return params


@dataclass(frozen=True)
class DescribeConfig(GenerateConfig):
    """Options of ``rgtools instructions describe``: the description prompt, written as one JSON file."""

    out: Path = Path("descriptions.json")
    """Descriptions JSON to write."""
    prompt: Path = DEFAULT_DESCRIPTION_PROMPT
    """Prompt YAML (Jinja2 messages and the answer's response schema)."""


@dataclass
class GenerateResult:
    records: list[InstructionRecord]
    failures: list[str] = field(default_factory=list)
    requests: int = 0
    cached: int = 0


def resolve_targets(targets: DatasetTargets, specs: Sequence[str]) -> list[tuple[int, str | None]]:
    """``["0", "mug/handle", "12/battery pack"]`` → ``[(0, None), (0, "handle"), (12, "battery pack")]``."""
    if not specs:
        return targets.targets(covered_only=True)
    by_name = {o.name: o.id for o in targets.catalog}
    out = []
    for spec in specs:
        obj_text, _, part = spec.partition("/")
        obj_text = obj_text.strip()
        object_id = int(obj_text) if obj_text.isdigit() else by_name.get(obj_text)
        part_or_none = part.strip() or None
        if object_id is None or not targets.has_target(object_id, part_or_none):
            raise ConfigError(f"--targets: unknown target {spec!r} in the {targets.dataset} catalog "
                              "(use ID, ID/part, name or name/part)")
        out.append((object_id, part_or_none))
    return out


def prompt_variables(targets: DatasetTargets, object_id: int, part: str | None) -> dict:
    """The template variables of one target (see ``prompts/generation/instructions.v1.yaml``)."""
    info = targets.info(object_id, part)
    terms = targets.lexicon[object_id]
    banned = terms.object_terms() | (terms.part_terms(part) if part else set())
    distractors = [o.name for o in targets.catalog if o.id != object_id and o.id in targets.covered]
    return {"target_name": info.name, "object_name": info.object_name, "category": info.category,
            "part": part, "description": info.description, "part_description": info.part_description,
            "other_parts": [p for p in info.parts if p != part], "parts": list(info.parts),
            "distractors": distractors, "banned": sorted(banned), "notes": ""}


def generate_instructions(cfg: GenerateConfig, chat: ChatFn | None = None) -> GenerateResult:
    """Generate draft implicit instructions for the configured targets and write them to ``cfg.out``.

    ``chat`` defaults to :func:`openai_chat` on ``cfg.base_url``; tests pass their own.
    """
    cfg.validate()
    targets = load_targets(cfg.dataset, cfg.catalog)
    wanted = resolve_targets(targets, cfg.targets)
    prompt = load_prompt(cfg.prompt)
    params = cfg.params(prompt)
    cache = ResponseCache(cfg.cache_path)
    if chat is None:
        chat = openai_chat(cfg.base_url, cfg.api_key, cfg.timeout_s)
    result = GenerateResult(records=[])
    for object_id, part in progress.track(wanted, desc="generate"):
        before = len(cache.entries)
        exchange = ask_json(chat, cache, prompt, prompt_variables(targets, object_id, part), cfg.model, params,
                            cfg.response_format, cfg.max_attempts)
        result.requests += len(cache.entries) - before
        result.cached += len(exchange.entries) - (len(cache.entries) - before)
        what = targets.describe(object_id, part)
        if exchange.answer is None:
            result.failures.append(f"{what}: no valid answer after {cfg.max_attempts} attempts "
                                   f"({exchange.error})")
            continue
        last = exchange.entries[-1]
        terms = targets.lexicon[object_id]
        leak = TermMatcher(terms.object_terms() | (terms.part_terms(part) if part else set()))
        for kind, key in (("question", "questions"), ("instruction", "instructions")):
            for text in exchange.answer[key]:
                note = f"model={cfg.model} prompt={prompt.ref} prompt_sha256={prompt.sha256[:12]} " \
                       f"cache={last['key'][:12]}"
                leaks = leak.find(text)
                if leaks:
                    note += f"; names the target: {', '.join(leaks)}"
                result.records.append(InstructionRecord.create(cfg.dataset, object_id, part, kind, "implicit",
                                                               text, status="draft", time=last["time"], note=note))
    unique = {r.id: r for r in result.records}
    result.records = sorted(unique.values(), key=lambda r: r.id)
    write_records(cfg.out, result.records)
    write_json(cfg.config_path, cfg.to_json(prompt))
    log.info("wrote %d draft records for %d targets to %s (%d requests, %d cached)", len(result.records),
             len(wanted), cfg.out, result.requests, result.cached)
    return result


def generate_descriptions(cfg: GenerateConfig, chat: ChatFn | None = None) -> dict:
    """Ask for object and part descriptions (the paper's first step) and write them as JSON to ``cfg.out``.

    Output: ``{"<object id>": {"description": str, "parts": {part: str}}}`` for the configured objects, ready to
    be reviewed and copied into a catalog's ``description`` / ``part_descriptions``.
    """
    cfg.validate()
    targets = load_targets(cfg.dataset, cfg.catalog)
    object_ids = sorted({oid for oid, _ in resolve_targets(targets, cfg.targets)})
    prompt = load_prompt(cfg.prompt)
    params = cfg.params(prompt)
    cache = ResponseCache(cfg.cache_path)
    if chat is None:
        chat = openai_chat(cfg.base_url, cfg.api_key, cfg.timeout_s)
    out: dict[str, dict] = {}
    failures = []
    for object_id in progress.track(object_ids, desc="describe"):
        variables = prompt_variables(targets, object_id, None)
        exchange = ask_json(chat, cache, prompt, variables, cfg.model, params, cfg.response_format,
                            cfg.max_attempts)
        if exchange.answer is None:
            failures.append(f"{targets.describe(object_id, None)}: {exchange.error}")
            continue
        out[str(object_id)] = exchange.answer
    write_json(cfg.out, out)
    write_json(cfg.config_path, cfg.to_json(prompt))
    if failures:
        raise RgtoolsError(f"{len(failures)} objects got no valid description: {'; '.join(failures)}")
    return out

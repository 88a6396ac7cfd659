"""Instruction stage figures: I/O, validation and merge speed, cached generation, and answerability.

Run: ``.venv/bin/python benchmarks/bench_instructions.py [--no-encoder]``. Prints one line per figure.

*Answerability* probes whether the shipped texts carry enough signal to name their target: a
nearest-centroid classifier is fitted on the ``train`` implicit texts of each target and scored on the
held-out ``test`` implicit texts (unseen instructions), once with bag-of-words TF-IDF vectors (numpy only) and
once with frozen all-MiniLM-L6-v2 embeddings (rgtools.models.text, the ``train`` extra). Chance is
1 / number of targets; a no-language model is at chance by construction.
"""

from __future__ import annotations

import argparse
import json
import tempfile
import time
from collections import Counter
from pathlib import Path

import numpy as np

from rgtools.instructions import bundled_instruction_files, load_approved, read_records
from rgtools.instructions.client import GenerateConfig, generate_instructions
from rgtools.instructions.merge import MergeConfig, merge_files
from rgtools.instructions.records import normalise_text
from rgtools.instructions.validate import ValidateConfig, run_validation


def timed(fn, repeat: int = 3) -> float:
    best = float("inf")
    for _ in range(repeat):
        start = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - start)
    return best


def tfidf(train_texts: list[str], test_texts: list[str]) -> tuple[np.ndarray, np.ndarray]:
    """(n, V) float32 unit TF-IDF rows of word unigrams and bigrams, vocabulary from ``train_texts``."""
    def grams(text):
        words = normalise_text(text).split()
        return words + [f"{a}_{b}" for a, b in zip(words, words[1:], strict=False)]

    docs = [grams(t) for t in train_texts]
    vocab = {g: i for i, g in enumerate(sorted({g for d in docs for g in d}))}
    df = np.zeros(len(vocab), np.float32)
    for d in docs:
        df[[vocab[g] for g in set(d)]] += 1
    idf = np.log((1 + len(docs)) / (1 + df)) + 1

    def encode(texts):
        out = np.zeros((len(texts), len(vocab)), np.float32)
        for row, text in enumerate(texts):
            for g, c in Counter(grams(text)).items():
                if g in vocab:
                    out[row, vocab[g]] = c
        out *= idf
        return out / np.maximum(np.linalg.norm(out, axis=1, keepdims=True), 1e-9)

    return encode(train_texts), encode(test_texts)


def centroid_predict(train_x: np.ndarray, train_y: np.ndarray, test_x: np.ndarray) -> np.ndarray:
    """(m,) int labels of cosine nearest-centroid classification; ``train_y`` is (n,) int."""
    labels = np.unique(train_y)
    centroids = np.stack([train_x[train_y == lab].mean(axis=0) for lab in labels])
    centroids /= np.maximum(np.linalg.norm(centroids, axis=1, keepdims=True), 1e-9)
    return labels[np.argmax(test_x @ centroids.T, axis=1)]


def scores(pred: np.ndarray, test_y: np.ndarray, object_of: np.ndarray) -> str:
    """Target accuracy, plus for parts the share whose object is right."""
    return f"{(pred == test_y).mean():.3f} (object right {(object_of[pred] == object_of[test_y]).mean():.3f})"


def answerability(dataset: str, use_encoder: bool) -> None:
    records = [r for r in load_approved(None, dataset) if r.style == "implicit"]
    keys = sorted({(r.object_id, r.part or "") for r in records})
    index = {k: i for i, k in enumerate(keys)}
    object_of = np.array([k[0] for k in keys])
    for level in ("object", "part"):
        subset = [r for r in records if (r.part is None) == (level == "object")]
        train = [r for r in subset if r.split == "train"]
        test = [r for r in subset if r.split == "test"]
        ty = np.array([index[(r.object_id, r.part or "")] for r in train])
        ey = np.array([index[(r.object_id, r.part or "")] for r in test])
        num_targets = len(set(ty.tolist()))
        trx, tex = tfidf([r.text for r in train], [r.text for r in test])
        acc = scores(centroid_predict(trx, ty, tex), ey, object_of)
        print(f"{dataset} {level}-level: {num_targets} targets, {len(train)} train / {len(test)} test implicit texts; "
              f"chance {1 / num_targets:.3f}; TF-IDF nearest-centroid accuracy {acc}")
        if use_encoder:
            from rgtools.models.text import MiniLMEncoder

            encoder = MiniLMEncoder()
            start = time.perf_counter()
            trx = encoder([r.text for r in train]).numpy()
            tex = encoder([r.text for r in test]).numpy()
            acc = scores(centroid_predict(trx, ty, tex), ey, object_of)
            print(f"{dataset} {level}-level: MiniLM nearest-centroid accuracy {acc} "
                  f"(encoding {len(train) + len(test)} texts took {time.perf_counter() - start:.1f} s)")


def _server():
    """A loopback endpoint that answers every generation request with the same valid draft."""
    from rgtools.testing import FakeChatServer

    answer = json.dumps({"questions": [f"Which thing helps with chore {i}?" for i in range(5)],
                         "instructions": [f"Bring me what I need for chore {i}." for i in range(5)]})
    return FakeChatServer(lambda body, n: answer)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--no-encoder", action="store_true", help="Skip the MiniLM answerability probe.")
    args = parser.parse_args()
    for dataset in ("synthetic", "graspnet"):
        files = bundled_instruction_files(dataset)
        n = sum(len(read_records(f)) for f in files)
        t_read = timed(lambda files=files: [read_records(f) for f in files])
        t_val = timed(lambda files=files: run_validation(ValidateConfig(files=tuple(files))))
        with tempfile.TemporaryDirectory() as tmp:
            t_merge = timed(lambda files=files, tmp=tmp: merge_files(
                MergeConfig(inputs=tuple(files), out=Path(tmp) / "m.jsonl")))
        print(f"{dataset}: {n} records; read {t_read * 1e3:.0f} ms, validate {t_val * 1e3:.0f} ms, "
              f"merge {t_merge * 1e3:.0f} ms")
    with _server() as server, tempfile.TemporaryDirectory() as tmp:
        cfg = GenerateConfig(base_url=server.url, model="bench", out=Path(tmp) / "d.jsonl")
        start = time.perf_counter()
        first = generate_instructions(cfg)
        t_first = time.perf_counter() - start
        start = time.perf_counter()
        again = generate_instructions(cfg)
        t_again = time.perf_counter() - start
    print(f"generate (loopback server, synthetic, {len(first.records) // 10} targets): first run {t_first:.2f} s "
          f"({first.requests} requests), cached re-run {t_again:.2f} s ({again.requests} requests)")
    for dataset in ("synthetic", "graspnet"):
        answerability(dataset, not args.no_encoder)


if __name__ == "__main__":
    main()

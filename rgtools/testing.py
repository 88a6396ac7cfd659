"""Offline stand-ins for tests and benchmarks: a loopback OpenAI-compatible server, a tiny random LLaVA, and\n:func:`run_cli` (the exit code of an in-process ``rgtools`` run).

Nothing here downloads: the server answers on 127.0.0.1 with whatever ``reply`` returns, and the LLaVA is
built from configs with a word-level tokenizer, so the clients, the judge and the LLaVA backend run end
to end on a CPU in seconds.
"""

from __future__ import annotations

import json
import threading
import time
from collections.abc import Callable, Iterable
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path
from typing import Any

#: What ``reply(body, n)`` may return: the answer text; ``("sleep", seconds, text)`` to answer late; or
#: ``("error", status, payload)`` to fail with an HTTP status and a JSON body.
Reply = Callable[[dict, int], Any]


class FakeChatServer:
    """``POST /v1/chat/completions`` on 127.0.0.1 answered by ``reply(body, n)`` (n: the request's number).

    Use as a context manager; ``requests`` holds every request body, ``base_url`` is the ``/v1`` URL.
    """

    def __init__(self, reply: Reply):
        self.reply, self.requests = reply, []
        server = self

        class Handler(BaseHTTPRequestHandler):
            def do_POST(self):  # noqa: N802 (http.server API)
                body = json.loads(self.rfile.read(int(self.headers["Content-Length"])))
                server.requests.append(body)
                answer = server.reply(body, len(server.requests))
                status = 200
                if isinstance(answer, tuple) and answer[0] == "sleep":
                    time.sleep(answer[1])
                    answer = answer[2]
                if isinstance(answer, tuple) and answer[0] == "error":
                    status, doc = answer[1], answer[2]
                else:
                    doc = {"id": "cmpl-1", "object": "chat.completion", "created": 0, "model": body["model"],
                           "choices": [{"index": 0, "finish_reason": "stop",
                                        "message": {"role": "assistant", "content": answer}}],
                           "usage": {"prompt_tokens": 1, "completion_tokens": 1, "total_tokens": 2}}
                payload = json.dumps(doc).encode()
                try:
                    self.send_response(status)
                    self.send_header("Content-Type", "application/json")
                    self.send_header("Content-Length", str(len(payload)))
                    self.end_headers()
                    self.wfile.write(payload)
                except OSError:  # the client timed out and went away
                    pass

            def log_message(self, *args):
                pass

        self.httpd = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
        self.thread = threading.Thread(target=self.httpd.serve_forever, daemon=True)

    @property
    def base_url(self) -> str:
        return f"http://127.0.0.1:{self.httpd.server_address[1]}/v1"

    url = base_url

    def __enter__(self) -> FakeChatServer:
        self.thread.start()
        return self

    def __exit__(self, *exc) -> None:
        self.httpd.shutdown()
        self.httpd.server_close()


def tiny_llava(path: str | Path, words: Iterable[str], *, layers: int = 2, hidden: int = 64, ffn: int = 128,
               image_size: int = 32, patch_size: int = 8, vision_hidden: int = 32) -> Path:
    """Save a random ``LlavaForConditionalGeneration`` (CLIP vision tower, Llama text model) to ``path``.

    The tokenizer is word-level over ``words`` plus ``USER ASSISTANT :`` and the special tokens
    ``<image>`` and ``[SPT]``; seeded, so the same arguments give the same weights.
    """
    import torch
    import transformers
    from tokenizers import Tokenizer, models, pre_tokenizers

    vocab_words = sorted(set(words) | {"USER", "ASSISTANT", ":"})
    vocab = {w: i for i, w in enumerate(["<unk>", "<s>", "</s>", "<pad>", *vocab_words])}
    tk = Tokenizer(models.WordLevel(vocab, unk_token="<unk>"))
    tk.pre_tokenizer = pre_tokenizers.Whitespace()
    tok = transformers.PreTrainedTokenizerFast(tokenizer_object=tk, unk_token="<unk>", bos_token="<s>",
                                               eos_token="</s>", pad_token="<pad>")
    tok.add_special_tokens({"additional_special_tokens": ["<image>", "[SPT]"]})
    cfg = transformers.LlavaConfig(
        vision_config=transformers.CLIPVisionConfig(hidden_size=vision_hidden, intermediate_size=2 * vision_hidden,
                                                    num_hidden_layers=2, num_attention_heads=4,
                                                    image_size=image_size, patch_size=patch_size),
        text_config=transformers.LlamaConfig(vocab_size=len(tok), hidden_size=hidden, intermediate_size=ffn,
                                             num_hidden_layers=layers, num_attention_heads=4, num_key_value_heads=4,
                                             bos_token_id=1, eos_token_id=2, pad_token_id=3),
        image_token_index=tok.convert_tokens_to_ids("<image>"), image_seq_length=(image_size // patch_size) ** 2)
    torch.manual_seed(0)
    path = Path(path)
    transformers.LlavaForConditionalGeneration(cfg).save_pretrained(path)
    tok.save_pretrained(path)
    return path


def run_cli(argv: Iterable[str | Path]) -> int:
    """Exit code of ``rgtools ARGV`` run in-process (the entry point exits even on success; a message is 1)."""
    from rgtools.cli import main

    try:
        main([str(a) for a in argv])
    except SystemExit as exc:
        return exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 1)
    return 0

"""Reasoning backends: generate ``[SPT] target name [SPT]`` and return the averaged target-name states.

Both backends follow the reasoning-grasping paper: the answer wraps the grasp target's name in two
``[SPT]`` tokens; the last-layer states of the tokens *between* them are averaged (``h_avg``) and passed
to the projection network. Index rule (documented choice): the state at the position of each name token
in the input sequence (HF convention: hidden states align with ``input_ids``), i.e. the state after the
model has read that token. A sample whose answer has no ``[SPT] … [SPT]`` pair (possible only when
generating) falls back to the mean over all generated positions.

* :class:`OfflineReasoner` trains on CPU with no download: the frozen bundled all-MiniLM-L6-v2 encodes the
  instruction (sentence embedding, cached), and a small GRU decoder generates the answer over MiniLM's
  WordPiece vocabulary plus ``[SPT]`` (input and output embeddings tied). With ``image=True`` (the default)
  it also looks at the RGB crop, as LLaVA does: a small CNN turns the crop into a grid of cell features
  (with their x, y), the instruction attends over the grid to condition the decoder on what is visible,
  and every decoder step attends over it again (Luong attention); the attended output state, which mixes
  the name token with the image cells it attended to, is what ``h_avg`` averages. So the generated name
  can depend on which objects and parts are in view, and ``h_avg`` carries where and what the target is.
* :class:`rgtools.models.llava.LlavaReasoner`: the paper's LLaVA + LoRA (local weights).
"""

from __future__ import annotations

import torch
import torch.nn.functional as F
from torch import nn

from rgtools.models.text import MiniLMEncoder

SPT = "[SPT]"


def answer_text(target_name: str) -> str:
    """The answer a reasoning backend is trained to generate."""
    return f"{SPT} {target_name} {SPT}"


def name_mask(ids: torch.Tensor, spt_id: int) -> tuple[torch.Tensor, torch.Tensor]:
    """Positions strictly between the first two ``spt_id`` tokens of each row.

    Parameters
    ----------
    ids : (B, T) int64
    spt_id : int

    Returns
    -------
    mask : (B, T) bool
        True at target-name positions.
    ok : (B,) bool
        The row has two ``[SPT]`` tokens with at least one token between them.
    """
    is_spt = ids == spt_id
    count = torch.cumsum(is_spt.long(), dim=1)
    mask = (count == 1) & ~is_spt
    ok = (is_spt.sum(1) >= 2) & mask.any(1)
    # Tokens after a lone [SPT] (no closing one) are not a name.
    mask &= ok[:, None]
    return mask, ok


def masked_mean(states: torch.Tensor, mask: torch.Tensor, fallback: torch.Tensor) -> torch.Tensor:
    """Mean of ``states`` (B, T, H) over ``mask`` (B, T); rows with an empty mask use ``fallback`` (B, T)."""
    use = torch.where(mask.any(1, keepdim=True), mask, fallback)
    weights = use.to(states.dtype).unsqueeze(-1)
    return (states * weights).sum(1) / weights.sum(1).clamp(min=1.0)


class ImageCells(nn.Module):
    """A small CNN: RGB crop (B, 3, S, S) in [0, 1] → cell features (B, N, H) with N = (S/8)², each cell's
    feature concatenated with its centre (x, y) in [−1, 1] before the projection so attention can use
    position as well as appearance."""

    def __init__(self, hidden: int, width: int = 32):
        super().__init__()
        self.net = nn.Sequential(
            nn.Conv2d(3, width, 3, stride=2, padding=1), nn.ReLU(),
            nn.Conv2d(width, 2 * width, 3, stride=2, padding=1), nn.ReLU(),
            nn.Conv2d(2 * width, 2 * width, 3, stride=2, padding=1), nn.ReLU())
        self.proj = nn.Linear(2 * width + 2, hidden)

    def forward(self, rgb: torch.Tensor) -> torch.Tensor:
        x = rgb.float()
        x = x - x.mean(dim=(1, 2, 3), keepdim=True)  # as GR-ConvNet's input: per-image mean removed
        feats = self.net(x)  # (B, 2W, S/8, S/8)
        b, _, h, w = feats.shape
        ys = torch.linspace(-1, 1, h, device=feats.device)
        xs = torch.linspace(-1, 1, w, device=feats.device)
        grid = torch.stack(torch.meshgrid(xs, ys, indexing="xy"), dim=0)  # (2, h, w): x, y
        feats = torch.cat([feats, grid.expand(b, -1, -1, -1)], dim=1)
        return self.proj(feats.flatten(2).transpose(1, 2))  # (B, N, H)


class OfflineReasoner(nn.Module):
    """MiniLM instruction encoder (frozen) + GRU answer decoder (trainable), attending to the image.

    Parameters
    ----------
    hidden : int
        H, the decoder's hidden size (also the size of ``h_avg``).
    layers : int
        GRU layers.
    max_answer_tokens : int
        Longest generated answer.
    image : bool
        Attend to the RGB crop (``batch["rgb"]``) through :class:`ImageCells`; False: the instruction only.
    token_readout : bool
        ``h_avg`` averages the output states plus the name tokens' embeddings (:meth:`_readout`); False: the
        output states alone.
    """

    frozen_prefixes = ("encoder.",)

    def __init__(self, hidden: int = 256, layers: int = 1, max_answer_tokens: int = 16, image: bool = True,
                 token_readout: bool = True):
        super().__init__()
        self.encoder = MiniLMEncoder()
        tok = self.encoder.tokenizer
        tok.add_special_tokens({"additional_special_tokens": [SPT]})
        ids = tok(SPT, add_special_tokens=False)["input_ids"]
        if len(ids) != 1:
            raise RuntimeError(f"{SPT} must encode to one token id, got {ids}")
        self.tokenizer = tok
        self.spt_id = ids[0]
        self.bos_id, self.eos_id, self.pad_id = tok.cls_token_id, tok.sep_token_id, tok.pad_token_id
        self.hidden_dim = hidden
        self.layers = layers
        self.max_answer_tokens = max_answer_tokens
        self.token_readout = token_readout
        vocab = len(tok)
        self.embed = nn.Embedding(vocab, hidden)
        self.init = nn.Linear(MiniLMEncoder.dim, hidden * layers)
        self.cond = nn.Linear(MiniLMEncoder.dim, hidden)
        self.gru = nn.GRU(2 * hidden, hidden, num_layers=layers, batch_first=True)
        self.out_bias = nn.Parameter(torch.zeros(vocab))
        nn.init.normal_(self.embed.weight, std=hidden ** -0.5)
        self.image = image
        if image:
            self.cells = ImageCells(hidden)
            self.key = nn.Linear(hidden, hidden)
            self.value = nn.Linear(hidden, hidden)
            self.query0 = nn.Linear(MiniLMEncoder.dim, hidden)  # the instruction's query over the cells
            self.query = nn.Linear(hidden, hidden)               # each decoder step's query
            self.combine = nn.Linear(2 * hidden, hidden)

    # -- pieces -------------------------------------------------------------------------------
    def _memory(self, batch: dict) -> tuple[torch.Tensor, torch.Tensor] | None:
        """Keys and values (B, N, H) of the image cells, or None (no image, or ``image=False``)."""
        rgb = batch.get("rgb") if self.image else None
        if rgb is None:
            return None
        cells = self.cells(rgb.to(self.embed.weight.device))
        return self.key(cells), self.value(cells)

    def _attend(self, query: torch.Tensor, memory: tuple[torch.Tensor, torch.Tensor]) -> torch.Tensor:
        """Scaled dot-product attention of queries (B, T, H) over the cells → contexts (B, T, H)."""
        keys, values = memory
        weights = torch.softmax(query @ keys.transpose(1, 2) * self.hidden_dim ** -0.5, dim=-1)
        return weights @ values

    def _context(self, instructions: list[str], memory=None) -> tuple[torch.Tensor, torch.Tensor]:
        sent = self.encoder(instructions).to(self.embed.weight.device)
        h0 = torch.tanh(self.init(sent)).view(-1, self.layers, self.hidden_dim).transpose(0, 1).contiguous()
        cond = self.cond(sent)
        if memory is not None:  # what in the image the instruction points at conditions every step
            cond = cond + self._attend(self.query0(sent)[:, None], memory)[:, 0]
        return h0, cond

    def _run(self, ids: torch.Tensor, h0: torch.Tensor, cond: torch.Tensor, state=None, memory=None):
        """(output states (B, T, H), logits (B, T, V), GRU state); the outputs mix in the attended cells
        when ``memory`` is given (without an image the attention term is zero)."""
        x = self.embed(ids)
        x = torch.cat([x, cond[:, None, :].expand(-1, x.shape[1], -1)], dim=-1)
        states, last = self.gru(x, h0 if state is None else state)
        if self.image:
            ctx = self._attend(self.query(states), memory) if memory is not None else torch.zeros_like(states)
            # residual, so the text-only path (ctx = 0 in the warm-up) keeps the GRU's states
            states = states + torch.tanh(self.combine(torch.cat([states, ctx], dim=-1)))
        logits = states @ self.embed.weight.T + self.out_bias
        return states, logits, last

    def _readout(self, ids: torch.Tensor, states: torch.Tensor) -> torch.Tensor:
        """The states ``h_avg`` averages (B, T, H): the output states plus the input token's embedding, scaled
        by √H to the states' size. A transformer's last-layer state keeps its input token in the residual
        stream; the GRU's does not (the state at the last name token is trained to predict ``[SPT]``, which
        ends every name), so without this the averaged states say little about *which* name it was."""
        if not self.token_readout:
            return states
        return states + self.embed(ids) * self.hidden_dim ** 0.5

    def encode_answers(self, target_names: list[str]) -> torch.Tensor:
        """(B, T) int64: ``[BOS] [SPT] name [SPT] [EOS]`` padded with ``[PAD]``."""
        rows = [[self.bos_id, *self.tokenizer(answer_text(n), add_special_tokens=False)["input_ids"],
                 self.eos_id][: self.max_answer_tokens + 1] for n in target_names]
        width = max(len(r) for r in rows)
        ids = torch.full((len(rows), width), self.pad_id, dtype=torch.long)
        for i, r in enumerate(rows):
            ids[i, : len(r)] = torch.tensor(r)
        return ids.to(self.embed.weight.device)

    # -- API shared with the LLaVA backend ---------------------------------------------------------
    def teacher_forced(self, batch: dict) -> tuple[torch.Tensor, torch.Tensor]:
        """Text loss (autoregressive CE on the answer) and ``h_avg`` (B, H) from the ground-truth answer."""
        seq = self.encode_answers(list(batch["target_name"]))
        memory = self._memory(batch)
        h0, cond = self._context(list(batch["instruction"]), memory)
        inputs, labels = seq[:, :-1], seq[:, 1:].clone()
        labels[labels == self.pad_id] = -100
        states, logits, _ = self._run(inputs, h0, cond, memory=memory)
        loss = F.cross_entropy(logits.reshape(-1, logits.shape[-1]), labels.reshape(-1), ignore_index=-100)
        mask, _ = name_mask(inputs, self.spt_id)
        return loss, masked_mean(self._readout(inputs, states), mask, inputs != self.pad_id)

    @torch.no_grad()
    def _greedy(self, h0: torch.Tensor, cond: torch.Tensor, memory=None) -> torch.Tensor:
        b = h0.shape[1]
        token = torch.full((b, 1), self.bos_id, dtype=torch.long, device=h0.device)
        out, state = [token], None
        done = torch.zeros(b, dtype=torch.bool, device=h0.device)
        for _ in range(self.max_answer_tokens):
            _, logits, state = self._run(token, h0, cond, state, memory=memory)
            token = logits[:, -1].argmax(-1, keepdim=True)
            token[done] = self.pad_id
            out.append(token)
            done |= token[:, 0] == self.eos_id
            if bool(done.all()):
                break
        return torch.cat(out, dim=1)

    @torch.no_grad()
    def _best_candidates(self, h0: torch.Tensor, cond: torch.Tensor, candidates: list[str], memory=None
                         ) -> torch.Tensor:
        """The most likely answer among ``candidates`` for each sample (exact sequence log-probability)."""
        b, n = h0.shape[1], len(candidates)
        cands = self.encode_answers(candidates)  # (N, T)
        inputs, labels = cands[:, :-1], cands[:, 1:]
        scores = torch.empty(b, n, device=h0.device)
        for i in range(b):  # one sample against all candidates at a time
            h = h0[:, i:i + 1].expand(-1, n, -1).contiguous()
            mem = None if memory is None else tuple(m[i:i + 1].expand(n, -1, -1) for m in memory)
            _, logits, _ = self._run(inputs, h, cond[i:i + 1].expand(n, -1), memory=mem)
            logp = logits.log_softmax(-1).gather(-1, labels.unsqueeze(-1)).squeeze(-1)
            scores[i] = (logp * (labels != self.pad_id)).sum(1)
        return cands[scores.argmax(1)]

    def generate(self, batch: dict, candidates: list[str] | None = None) -> tuple[list[str], torch.Tensor, list[bool]]:
        """Greedy answers, or with ``candidates`` (e.g. the catalog's target names) the most likely of those
        answers; returns the decoded target names, ``h_avg`` (B, H) and whether each answer had an
        ``[SPT] … [SPT]`` pair."""
        memory = self._memory(batch)
        h0, cond = self._context(list(batch["instruction"]), memory)
        seq = self._greedy(h0, cond, memory) if not candidates else self._best_candidates(
            h0, cond, list(candidates), memory)
        mask, ok = name_mask(seq, self.spt_id)
        names = [self.tokenizer.decode(seq[i][mask[i]].tolist()).strip() for i in range(len(seq))]
        return names, self._states_of(seq, h0, cond, memory), ok.tolist()

    # -- name verification (ModelConfig.verify_names) ----------------------------------------------
    @staticmethod
    def _repeat(h0: torch.Tensor, cond: torch.Tensor, memory, n: int):
        """Each sample's decoder context repeated ``n`` times, sample-major: h0 (L, B·n, H), cond (B·n, H), memory."""
        mem = None if memory is None else tuple(m.repeat_interleave(n, dim=0) for m in memory)
        return h0.repeat_interleave(n, dim=1), cond.repeat_interleave(n, dim=0), mem

    def _states_of(self, seq: torch.Tensor, h0, cond, memory) -> torch.Tensor:
        """h_avg (B, H) of answer sequences ``seq`` (B, T) that start with ``[BOS]``."""
        states, _, _ = self._run(seq, h0, cond, memory=memory)
        mask, _ = name_mask(seq, self.spt_id)
        return masked_mean(self._readout(seq, states), mask, (seq != self.pad_id) & (seq != self.bos_id))

    def answer_states(self, batch: dict, names: list[list[str]]) -> torch.Tensor:
        """h_avg (B, N, H) of N given answers per sample, teacher-forced on the sample's instruction and image:
        the feature each name would be fused with (the verifier's negatives)."""
        b, n = len(names), len(names[0])
        memory = self._memory(batch)
        h0, cond = self._context(list(batch["instruction"]), memory)
        seq = self.encode_answers([name for row in names for name in row])  # (B·N, T)
        h, c, mem = self._repeat(h0, cond, memory, n)
        return self._states_of(seq, h, c, mem).view(b, n, -1)

    def _trie(self, candidates: tuple[str, ...]) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        """The answers ``[SPT] name [SPT] [EOS]`` of ``candidates`` as a token trie below ``[BOS]``: per node its
        child tokens (N, C) (−1: none) and child nodes (N, C), and whether the node ends an answer (N,)."""
        cached = getattr(self, "_trie_cache", None)
        if cached is not None and cached[0] == candidates:
            return cached[1]
        children: list[dict[int, int]] = [{}]
        for row in self.encode_answers(list(candidates))[:, 1:].tolist():
            node = 0
            for token in row:
                if token == self.pad_id:
                    break
                if token not in children[node]:
                    children[node][token] = len(children)
                    children.append({})
                node = children[node][token]
        width = max(1, max(len(c) for c in children))
        tokens = torch.full((len(children), width), -1, dtype=torch.long)
        nodes = torch.zeros((len(children), width), dtype=torch.long)
        for i, c in enumerate(children):
            for j, (token, child) in enumerate(c.items()):
                tokens[i, j], nodes[i, j] = token, child
        leaf = torch.tensor([not c for c in children])
        device = self.embed.weight.device
        trie = (tokens.to(device), nodes.to(device), leaf.to(device))
        self._trie_cache = (candidates, trie)
        return trie

    @torch.no_grad()
    def rank_answers(self, batch: dict, candidates: list[str], k: int
                     ) -> tuple[list[list[str]], torch.Tensor, torch.Tensor]:
        """The ``k`` most likely answers among ``candidates`` per sample, found by a beam search of width 2k over
        the candidates' token trie. Each step scores only the beams, so the cost does not grow with the number
        of candidates as :meth:`_best_candidates`'s does; the search is exact when 2k ≥ the number of candidates,
        and the log-probabilities of the answers it returns are exact in any case.

        Returns
        -------
        names : B lists of k target names (k at most the number of candidates), most likely first
        logp : (B, k) float, log p(answer | instruction, image)
        h_avg : (B, k, H) the states each answer would be fused with
        """
        memory = self._memory(batch)
        h0, cond = self._context(list(batch["instruction"]), memory)
        tokens, nodes, leaf = self._trie(tuple(candidates))
        b, width, device = h0.shape[1], tokens.shape[1], h0.device
        answers = max(1, min(k, int(leaf.sum())))
        k = min(2 * answers, int(leaf.sum()))  # the beams
        h, c, mem = self._repeat(h0, cond, memory, k)
        node = torch.zeros((b, k), dtype=torch.long, device=device)
        score = torch.full((b, k), float("-inf"), device=device)
        score[:, 0] = 0.0  # one live beam at the root: no duplicates
        seq = torch.full((b * k, 1), self.bos_id, dtype=torch.long, device=device)
        state = None
        offsets = (torch.arange(b, device=device) * k)[:, None]
        for _ in range(self.max_answer_tokens + 1):
            done = leaf[node]
            if bool(done.all()):
                break
            _, logits, state = self._run(seq[:, -1:], h, c, state, memory=mem)
            logp = logits[:, -1].log_softmax(-1).view(b, k, -1)
            child_tokens = tokens[node]  # (B, k, C)
            step = torch.where(child_tokens >= 0, logp.gather(-1, child_tokens.clamp(min=0)), float("-inf"))
            # a finished answer carries on unchanged, as its own only child
            stay = torch.full_like(step, float("-inf"))
            stay[..., 0] = 0.0
            step = torch.where(done[..., None], stay, step)
            score, index = (score[..., None] + step).view(b, -1).topk(k, dim=1)
            parent, slot = index // width, index % width
            parent_node, parent_done = node.gather(1, parent), done.gather(1, parent)
            token = tokens[parent_node, slot]
            node = torch.where(parent_done, parent_node, nodes[parent_node, slot])
            token = torch.where(parent_done | (token < 0), self.pad_id, token)
            rows = (parent + offsets).view(-1)
            seq = torch.cat([seq[rows], token.view(-1, 1)], dim=1)
            state = state[:, rows]
        h_avg = self._states_of(seq, h, c, mem).view(b, k, -1)[:, :answers]
        mask, _ = name_mask(seq, self.spt_id)
        names = [self.tokenizer.decode(seq[i][mask[i]].tolist()).strip() for i in range(len(seq))]
        return [names[i * k:i * k + answers] for i in range(b)], score[:, :answers], h_avg

    def warm_up(self, pairs: list[tuple[str, str]], steps: int, *, lr: float = 2e-3, batch_size: int = 32,
                seed: int = 0) -> list[float]:
        """Text-only pre-training on (instruction, target name) pairs; returns the per-step text losses.
        (No images: the attention term is zero, so this trains the decoder's reading of instructions.)

        The paper's reasoning module is a pre-trained LLaVA that already reads instructions; this backend's
        decoder starts from random weights and otherwise learns to name targets only during the first
        two epochs of the joint training. The warm-up needs no images (a step costs a fraction of a second
        on a CPU), samples pairs uniformly, and uses its own Adam with a cosine-annealed learning rate.
        """
        from rgtools.models.warmup import warm_up

        was_training = self.training
        self.train()
        losses = warm_up(lambda batch: self.teacher_forced(batch)[0], [p for p in self.parameters() if p.requires_grad],
                         pairs, steps, lr=lr, batch_size=batch_size, seed=seed, label="reasoner warm-up")
        self.train(was_training)
        return losses

    def name_ids(self, name: str) -> list[int]:
        return self.tokenizer(name, add_special_tokens=False)["input_ids"]

    def set_frozen(self, frozen: bool) -> None:
        """Freeze (from the third epoch, with λt = 0) or unfreeze the trainable decoder."""
        for name, p in self.named_parameters():
            if not name.startswith(self.frozen_prefixes):
                p.requires_grad_(not frozen)

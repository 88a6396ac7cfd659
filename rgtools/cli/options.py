"""Command-line options generated from the config dataclasses: one declaration per option.

A stage's config dataclass is the single place that declares an option: its field gives the name, type and
default, and the docstring under the field (the attribute docstring, as in the rest of rgtools) gives the
``--help`` text. :func:`config_command` turns a function ``fn(cfg, **extra)`` into a typer command whose
options are the config's fields (nested dataclass fields are flattened: ``TrainConfig.model.channels`` is
``--channels``), builds the config from the parsed values and calls ``fn`` with it.

Type mapping: ``str``/``int``/``float``/``Path`` and their ``| None`` forms are plain options; ``bool`` is a
``--flag/--no-flag`` pair; ``Literal[...]`` becomes a choice; ``list[str]``/``tuple[str, ...]`` is repeatable
and comma-separated (``--cameras kinect,realsense``); ``list[Path]`` is repeatable; id lists
(``list[int]``/``tuple[int, ...]``) take ranges through :mod:`rgtools.ids` (scene fields also split names).
"""

from __future__ import annotations

import ast
import dataclasses
import functools
import inspect
import re
import textwrap
import types
import typing
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Annotated, Any, Literal

import typer

from rgtools import ids as id_ranges
from rgtools.errors import ConfigError


def examples_block(*lines: str) -> str:
    """An ``Examples`` block for a command's ``--help`` epilog."""
    body = "\n\n".join(f"    $ {line}" for line in lines)
    return f"**Examples**\n\n{body}"


#: ``{module name: [command functions, in definition order]}``, filled by :func:`command`
_COMMANDS: dict[str, list[Callable[..., Any]]] = {}


def command(name: str, *, examples: Sequence[str] = ()) -> Callable[[Callable[..., Any]], Callable[..., Any]]:
    """Declare a function as the command ``name``: its docstring is the ``--help`` text, ``examples`` the
    command lines shown under it. :func:`add_commands` adds a module's commands to an app."""
    epilog = examples_block(*examples)

    def declare(fn: Callable[..., Any]) -> Callable[..., Any]:
        fn.__command__ = (name, epilog)  # type: ignore[attr-defined]
        _COMMANDS.setdefault(fn.__module__, []).append(fn)
        return fn

    return declare


def add_commands(app: typer.Typer, module: str) -> None:
    """Add the commands that ``module`` (a module name) declares with :func:`command` to ``app``, in the order
    they are defined (the order ``--help`` lists them in)."""
    for fn in _COMMANDS.get(module, []):
        name, epilog = fn.__command__  # type: ignore[attr-defined]
        # a docstring's line breaks are only layout: one paragraph per blank-line-separated block
        paragraphs = [" ".join(p.split()) for p in inspect.getdoc(fn).split("\n\n")]  # type: ignore[union-attr]
        app.command(name, help="\n\n".join(paragraphs), epilog=epilog)(fn)


@functools.cache
def field_docs(cls: type) -> dict[str, str]:
    """Attribute docstrings of a dataclass (and its bases): ``{field: first paragraph, one line}``."""
    docs: dict[str, str] = {}
    for klass in reversed(cls.__mro__):
        if not dataclasses.is_dataclass(klass):
            continue
        try:
            source = textwrap.dedent(inspect.getsource(klass))
        except (OSError, TypeError):  # no source (frozen app): options still work, without help text
            continue
        lines = source.splitlines()
        body = ast.parse(source).body[0].body  # type: ignore[attr-defined]
        for node in body:  # "#: comment" lines above a field (Sphinx style)
            if isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
                above = []
                for line in reversed(lines[: node.lineno - 1]):
                    if not line.strip().startswith("#:"):
                        break
                    above.insert(0, line.strip()[2:].strip())
                if above:
                    text = " ".join(above)
                    docs[node.target.id] = text[:1].upper() + text[1:] + ("" if text.endswith(".") else ".")
        for node, nxt in zip(body, body[1:], strict=False):
            if (isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name)
                    and isinstance(nxt, ast.Expr) and isinstance(nxt.value, ast.Constant)
                    and isinstance(nxt.value.value, str)):
                paragraph = " ".join(inspect.cleandoc(nxt.value.value).split("\n\n")[0].split())
                if len(paragraph) > 200:  # --help gets the first sentence of a long explanation
                    paragraph = re.split(r"(?<=[.!?])\s", paragraph, maxsplit=1)[0]
                docs[node.target.id] = paragraph
    return docs


@dataclasses.dataclass(frozen=True)
class _Option:
    path: tuple[str, ...]  # ("model", "channels")
    param: str  # the Python parameter name of the generated command
    annotation: Any
    default: Any
    convert: Callable[[Any], Any] | None
    field_type: Any = None


def _strip_none(tp: Any) -> tuple[Any, bool]:
    args = typing.get_args(tp)
    if typing.get_origin(tp) in (typing.Union, types.UnionType) and type(None) in args:
        rest = [a for a in args if a is not type(None)]
        return (rest[0] if len(rest) == 1 else tp), True
    return tp, False


def _comma_list(values: list[str] | None) -> list[str] | None:
    if values is None:
        return None
    return [v.strip() for value in values for v in str(value).split(",") if v.strip()]


def _fixed_tuple(text: str, types_: tuple[type, ...], flag: str) -> tuple:
    parts = [p.strip() for p in str(text).split(",")]
    try:
        if len(parts) != len(types_):
            raise ValueError
        return tuple(t(p) for t, p in zip(types_, parts, strict=True))
    except ValueError:
        names = ",".join(t.__name__ for t in types_)
        raise ConfigError(f"{flag}: expected {len(types_)} comma-separated values ({names}), got {text!r}") from None


def _cli_type(name: str, tp: Any, flag: str) -> tuple[Any, Callable[[Any], Any] | None]:
    """(typer annotation, converter from the parsed value to the field's value) for one field type."""
    base, optional = _strip_none(tp)
    origin, args = typing.get_origin(base), typing.get_args(base)
    if origin is tuple and len(args) > 1 and Ellipsis not in args:  # fixed size: "X0,Y0,SIDE"
        return (str | None), (lambda v: None if v is None else _fixed_tuple(v, args, flag))
    if origin in (list, tuple) and args:
        item = args[0]
        as_seq: Callable[[list], Any] = tuple if origin is tuple else list
        if item is int:
            parse = id_ranges.parse_scene_ids if "scene" in name else id_ranges.parse_ids
            return (str | None), (lambda v: None if v is None else as_seq(parse(v, flag)))
        if item is Path:
            return (list[Path] | None), (lambda v: None if v is None else as_seq(v))
        return (list[str] | None), (lambda v: None if v is None else as_seq(_comma_list(v)))
    if origin is Literal or base in (str, int, float, bool, Path):
        return (base | None) if optional else base, None
    raise TypeError(f"config field {name!r}: no command-line form for type {tp!r}")


def _metavar(tp: Any, annotation: Any, convert: Callable[[Any], Any] | None) -> str | None:
    if convert is None:
        return None
    base, _ = _strip_none(tp)
    args = typing.get_args(base)
    if typing.get_origin(base) is tuple and len(args) > 1 and Ellipsis not in args:
        return ",".join(t.__name__.upper() for t in args)  # a fixed tuple: "INT,INT"
    return "IDS" if annotation == (str | None) else "PATH" if annotation == (list[Path] | None) else "A,B"


def _options(cls: type, prefix: tuple[str, ...], flags: dict[str, str], exclude: set[str],
             nested: set[str]) -> list[tuple[_Option, str, str]]:
    hints = typing.get_type_hints(cls)
    docs = field_docs(cls)
    found: list[tuple[_Option, str, str]] = []
    for f in dataclasses.fields(cls):
        key = ".".join((*prefix, f.name))
        if key in exclude or not f.init:
            continue
        tp = hints[f.name]
        if dataclasses.is_dataclass(tp) and key in nested:
            found += _options(tp, (*prefix, f.name), flags, exclude, nested)
            continue
        flag = flags.get(key, "--" + f.name.replace("_", "-"))
        if f.default is not dataclasses.MISSING:
            default = f.default
        elif f.default_factory is not dataclasses.MISSING:
            default = f.default_factory()
        else:
            default = ...
        annotation, convert = _cli_type(f.name, tp, flag.split("/")[0])
        if convert is not None and default is not ...:  # show ids / lists as the user types them
            default = None if default in (None, (), []) else (
                ",".join(map(str, default)) if annotation == (str | None) else list(default))
        if annotation is bool and default is True and "/" not in flag:  # a default-off flag is just --flag
            flag = f"{flag}/--no-{flag[2:]}"
        param = "_".join((*prefix, f.name))
        found.append((_Option((*prefix, f.name), param, annotation, default, convert, tp), flag, docs.get(f.name, "")))
    return found


def _build(cls: type, values: dict[tuple[str, ...], Any], prefix: tuple[str, ...] = ()) -> Any:
    kwargs: dict[str, Any] = {}
    for f in dataclasses.fields(cls):
        path = (*prefix, f.name)
        if path in values:
            kwargs[f.name] = values[path]
        elif any(p[: len(path)] == path for p in values):
            kwargs[f.name] = _build(typing.get_type_hints(cls)[f.name], values, path)
    return cls(**kwargs)


def config_command(config: type, *, flags: dict[str, str] | None = None, exclude: tuple[str, ...] = (),
                   nested: tuple[str, ...] = (), helps: dict[str, str] | None = None,
                   required: tuple[str, ...] = (), arguments: tuple[str, ...] = ()
                   ) -> Callable[[Callable[..., Any]], Callable[..., Any]]:
    """Decorate ``fn(cfg, **extra)`` into a typer command with one option per field of ``config``.

    ``flags`` renames options (``{"model.use_depth": "--depth"}``), ``exclude`` hides fields (dotted paths),
    ``nested`` lists dataclass fields whose own fields become options, ``helps`` overrides a field's help
    where the command needs other words, ``required`` makes options mandatory, ``arguments`` makes fields
    positional (``rgtools instructions merge A.jsonl B.jsonl``). Parameters of ``fn`` after
    the config are extra command options declared the usual typer way (``--json`` and the like).
    """
    flags, helps = flags or {}, helps or {}
    options = _options(config, (), flags, set(exclude), set(nested))

    def decorate(fn: Callable[..., Any]) -> Callable[..., Any]:
        sig = inspect.signature(fn)
        extras = list(sig.parameters.values())[1:]
        hints = typing.get_type_hints(fn, include_extras=True)
        params, annotations = [], {}
        taken = {p.name for p in extras}
        for opt, flag, doc in options:
            key = ".".join(opt.path)
            help_text = helps.get(key, doc)
            default = ... if key in required or (key in arguments and opt.default is ...) else opt.default
            if key in arguments:
                typer_opt = typer.Argument(help=help_text, show_default=default not in (..., None),
                                           metavar=opt.param.upper())
            else:
                typer_opt = typer.Option(*flag.split(" "), help=help_text, show_default=default not in (..., None),
                                         metavar=_metavar(opt.field_type, opt.annotation, opt.convert))
            ann = Annotated[opt.annotation, typer_opt]
            if opt.param in taken:
                raise TypeError(f"{fn.__name__}: option {opt.param!r} is both a config field and a parameter")
            params.append(inspect.Parameter(opt.param, inspect.Parameter.KEYWORD_ONLY, default=default,
                                            annotation=ann))
            annotations[opt.param] = ann
        for p in extras:
            params.append(p.replace(kind=inspect.Parameter.KEYWORD_ONLY, annotation=hints.get(p.name, p.annotation)))
            annotations[p.name] = hints.get(p.name, p.annotation)
        by_param = {opt.param: opt for opt, _, _ in options}

        @functools.wraps(fn)
        def command(**kwargs: Any) -> Any:
            values = {}
            for name, opt in by_param.items():
                value = kwargs.pop(name)
                if value is None and opt.convert is not None:
                    continue  # a list option not given: the field's own default (a factory's [] or None)
                values[opt.path] = opt.convert(value) if opt.convert else value
            return fn(_build(config, values), **kwargs)

        command.__signature__ = inspect.Signature(params)  # type: ignore[attr-defined]
        command.__annotations__ = annotations
        command.__wrapped_config__ = config  # type: ignore[attr-defined]
        del command.__wrapped__  # typer must read the generated signature, not fn's
        return command

    return decorate


def flag_name(text: str) -> str:
    """``"--max-grasps"`` → ``"max_grasps"`` (for messages that quote an option)."""
    return re.sub(r"^-+", "", text).replace("-", "_")

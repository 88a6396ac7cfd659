"""Options generated from config dataclasses: names, types, defaults, help, choices, ids, nesting."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Annotated, Literal

import typer
from typer.testing import CliRunner

from rgtools.cli.options import add_commands, command, config_command, field_docs


@dataclass
class Inner:
    width: int = 32
    """Channel width C."""
    use_depth: bool = False
    """Feed depth too."""


@dataclass
class Outer:
    root: Path = Path(".")
    """Dataset root."""
    executor: Literal["serial", "process"] = "serial"
    """How to run the jobs."""
    scenes: tuple[int, ...] | None = None
    """Scene ids; None = all."""
    cameras: tuple[str, ...] = ("kinect", "realsense")
    #: placeholder so the next field's comment is not taken for this one
    crop: tuple[int, int, int] | None = None
    """Crop x0, y0, side."""
    inner: Inner = field(default_factory=Inner)
    """The model."""
    plots: bool = True
    """Write plots. A second sentence that the help does not need once the first one is long enough to say everything a user must know about this option, which it now is, so the rest is cut, as it would be for any other explanation of this length or more."""


def _app(seen: list) -> typer.Typer:
    app = typer.Typer()

    @app.command()
    @config_command(Outer, nested=("inner",), required=("root",), flags={"inner.use_depth": "--depth"})
    def run(cfg: Outer, as_json: Annotated[bool, typer.Option("--json")] = False) -> None:
        seen.append((cfg, as_json))

    return app


def test_generated_options_parse_into_the_config():
    seen: list = []
    result = CliRunner().invoke(_app(seen), ["--root", "r", "--executor", "process", "--scenes", "train,150",
                                             "--cameras", "kinect", "--crop", "1,2,30", "--width", "16", "--depth",
                                             "--no-plots", "--json"])
    assert result.exit_code == 0, result.output
    cfg, as_json = seen[0]
    assert cfg == Outer(root=Path("r"), executor="process", scenes=(*range(100), 150), cameras=("kinect",),
                        crop=(1, 2, 30), inner=Inner(width=16, use_depth=True), plots=False)
    assert as_json is True


def test_defaults_come_from_the_dataclass_and_bad_values_are_usage_errors():
    seen: list = []
    assert CliRunner().invoke(_app(seen), ["--root", "r"]).exit_code == 0
    assert seen[0][0] == Outer(root=Path("r"))
    bad = CliRunner().invoke(_app([]), ["--root", "r", "--executor", "dask"])
    assert bad.exit_code == 2 and "dask" in bad.output
    assert CliRunner().invoke(_app([]), []).exit_code == 2  # --root is required
    crop = CliRunner().invoke(_app([]), ["--root", "r", "--crop", "1,2"])
    assert crop.exit_code != 0 and "--crop" in str(crop.exception)


def test_help_is_the_field_docstring():
    docs = field_docs(Outer)
    assert docs["executor"] == "How to run the jobs." and docs["scenes"] == "Scene ids; None = all."
    assert docs["plots"] == "Write plots."  # long paragraphs are cut to their first sentence
    assert "cameras" not in docs or docs["cameras"] != "Crop x0, y0, side."
    params = {p.name: p for p in typer.main.get_command(_app([])).params}
    assert params["executor"].help == "How to run the jobs." and params["inner_width"].help == "Channel width C."
    assert params["inner_use_depth"].opts == ["--depth"]
    assert CliRunner().invoke(_app([]), ["--help"]).exit_code == 0


def test_every_train_option_is_declared_once():
    """The train command's options are exactly the config fields plus the command's own switches (--preset,
    --print-config, --json): nothing copied by hand."""
    import dataclasses

    from rgtools.cli import app
    from rgtools.models.config import ModelConfig, TrainConfig

    command = typer.main.get_command(app).commands["train"]
    names = {p.name for p in command.params}
    fields = {f.name for f in dataclasses.fields(TrainConfig) if f.name != "model"}
    fields |= {f"model_{f.name}" for f in dataclasses.fields(ModelConfig)}
    assert names - fields == {"as_json", "preset", "print_config"} and fields <= names
    lora = next(p for p in command.params if p.name == "model_lora_alpha")
    assert lora.default == ModelConfig().lora_alpha


@command("say-hello", examples=("rgtools say-hello --name ana",))
def _say_hello(name: str = "you") -> None:
    """Print a greeting: one line,
    wrapped in the source only.

    A second paragraph."""
    typer.echo(f"hello {name}")


@command("say-bye")
def _say_bye() -> None:
    """Print a farewell."""
    typer.echo("bye")


def test_declared_commands_get_their_docstring_as_help_and_their_examples():
    app = typer.Typer(rich_markup_mode="markdown")
    add_commands(app, __name__)
    commands = typer.main.get_command(app).commands
    assert list(commands) == ["say-hello", "say-bye"]  # definition order, the order --help lists
    hello = commands["say-hello"]
    assert hello.help == "Print a greeting: one line, wrapped in the source only.\n\nA second paragraph."
    assert hello.epilog == "**Examples**\n\n    $ rgtools say-hello --name ana"
    assert CliRunner().invoke(app, ["say-hello", "--name", "ana"]).output == "hello ana\n"

"""Every ``rgtools`` command in the README parses against the real CLI.

The README's commands are the tour a new user copies; this test keeps them true to the code (a renamed
option or command fails here). What each command does is tested by its stage's own tests; the demo
test runs the whole pipeline.
"""

import re
import shlex
from pathlib import Path

import pytest
import typer

from rgtools.cli import app

README = Path(__file__).resolve().parent.parent / "README.md"


def readme_commands() -> list[str]:
    text = README.read_text(encoding="utf-8")
    commands = []
    for block in re.findall(r"```bash\n(.*?)```", text, flags=re.S):
        block = re.sub(r"\\\n\s*", " ", block)  # join continuation lines
        for line in block.splitlines():
            line = line.split("  #")[0].strip()
            if "rgtools " in line and not line.startswith(("make", "pip")):
                commands.append(line[line.index("rgtools "):])
    return commands


def parse(command, args: list[str], parent=None):
    """Parse ``args`` like the CLI would, down to the leaf command, without running it."""
    ctx = command.make_context(command.name or "rgtools", list(args), parent=parent)
    if hasattr(command, "resolve_command"):  # a group (typer vendors its own click)
        rest = [*getattr(ctx, "_protected_args", []), *ctx.args]
        assert rest, f"{command.name}: no subcommand given"
        _, sub, sub_args = command.resolve_command(ctx, rest)
        return parse(sub, sub_args, ctx)
    return ctx


def test_readme_has_the_tour():
    commands = readme_commands()
    assert len(commands) >= 20
    stages = {shlex.split(c)[1] for c in commands}
    for stage in ("synth", "check", "parts", "annotate", "assign", "project", "stats", "instructions", "export",
                  "train", "eval", "predict"):
        assert stage in stages, f"README shows no 'rgtools {stage}' command"


@pytest.mark.parametrize("line", readme_commands())
def test_readme_command_parses(line):
    root = typer.main.get_command(app)
    ctx = parse(root, shlex.split(line)[1:])
    assert ctx.command.callback is not None


def test_a_wrong_option_fails_to_parse():
    root = typer.main.get_command(app)
    with pytest.raises(Exception, match="No such option"):
        parse(root, ["synth", "--out", "x", "--no-such-option"])
    with pytest.raises(Exception, match="No such command"):
        parse(root, ["no-such-command"])

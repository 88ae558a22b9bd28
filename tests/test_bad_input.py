"""Hostile and mistaken input, kept as data (tests/data/bad/*.toml, the first line of each
'# expect: TEXT'): `check` and `run` answer every one with exit code 2 and a message naming
the field, the value or the fix, never a traceback or a hang, and `run` writes nothing."""

import signal
from pathlib import Path

import pytest
from typer.testing import CliRunner

from hybridflume.cli import app

BAD = sorted((Path(__file__).parent / "data" / "bad").glob("*.toml"))
SECONDS = 60
runner = CliRunner()


def _expected(path: Path) -> str:
    first = path.read_bytes().splitlines()[0].decode("ascii")
    assert first.startswith("# expect: "), f"{path.name}: first line must be '# expect: ...'"
    return first.removeprefix("# expect: ")


def _invoke(args):
    """The command, stopped with an error after SECONDS: a hang fails the test."""
    def hang(signum, frame):
        raise TimeoutError(f"{' '.join(args)} still running after {SECONDS} s")

    previous = signal.signal(signal.SIGALRM, hang)
    signal.alarm(SECONDS)
    try:
        return runner.invoke(app, args)
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, previous)


def test_the_corpus_is_large_enough():
    assert len(BAD) >= 70


@pytest.mark.parametrize("path", BAD, ids=[p.stem for p in BAD])
def test_check_and_run_refuse_bad_input_with_one_clear_line(path, tmp_path):
    expected = _expected(path)
    for args in (["check", str(path)], ["run", str(path), "-o", str(tmp_path / "run")]):
        result = _invoke(args)
        output = " ".join(result.output.split())      # rich wraps long lines
        assert result.exit_code == 2, f"{args[0]}: exit {result.exit_code}\n{result.output}"
        assert isinstance(result.exception, SystemExit), repr(result.exception)
        assert "Traceback" not in output
        assert expected in output, f"{args[0]}: '{expected}' not in: {output}"
    assert not (tmp_path / "run").exists()

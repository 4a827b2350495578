"""`mach3-sumo`: evaluate policies on SUMO networks, build the bundled networks, benchmark.

Bad input ends with one line on stderr naming the problem and exit code 2, never a traceback.
The commands live in `commands/`, one module each; this is the entry point: the top parser, the signals
and the errors that end a command with one line.
"""

from __future__ import annotations

import argparse
import signal
import sys
import threading

from . import __version__

# Everything heavier is imported inside main(), so that Ctrl-C during start-up ends cleanly too.


def build_parser() -> argparse.ArgumentParser:
    """The `mach3-sumo` parser: --version and one sub-parser per command, each setting its handler `func`."""
    from .commands import attach, bench, compare, evaluate, net, render, sweep, train
    from .commands.common import Parser

    parser = Parser(prog="mach3-sumo", description=__doc__.splitlines()[0])
    parser.add_argument("--version", action="version", version=f"mach3-sumo {__version__}")
    commands = parser.add_subparsers(dest="command", required=True, parser_class=Parser)
    for command in (evaluate, compare, render, sweep, train, attach, net, bench):
        command.register(commands)
    return parser


class Terminated(KeyboardInterrupt):
    """SIGTERM (`kill`, `timeout`, a batch scheduler ending a job) or SIGHUP (the terminal closed): handled as
    Ctrl-C is, so that worker processes are stopped and tables stay whole (a training run goes on from its
    last checkpoint with `--resume`, as after Ctrl-C). `signal_number` is the signal's."""

    def __init__(self, signal_number: int = signal.SIGTERM):
        super().__init__(signal_number)
        self.signal_number = int(signal_number)


TERMINATING = (signal.SIGTERM, signal.SIGHUP)
"""The signals handled as Ctrl-C; the exit code is 128 + the signal's number (143, 129), as a shell's."""


def _terminate(number: int, frame) -> None:
    raise Terminated(number)


def main(argv: list[str] | None = None) -> int:
    """Run the command of `argv` (default: sys.argv); its exit code (130 after Ctrl-C, 143 after SIGTERM, 129
    after SIGHUP)."""
    main_thread = threading.current_thread() is threading.main_thread()  # signals are the main thread's
    previous = {number: signal.signal(number, _terminate) for number in TERMINATING} if main_thread else {}
    try:
        return _run(argv)
    except BaseException as error:
        interrupt = _interrupted(error)
        if interrupt is None:
            raise
        word = "terminated" if isinstance(interrupt, Terminated) else "interrupted"
        print(f"mach3-sumo: {word} (finished episodes are kept)", file=sys.stderr)
        return 128 + interrupt.signal_number if isinstance(interrupt, Terminated) else 130
    finally:
        for number, handler in previous.items():
            signal.signal(number, handler)


def _interrupted(error: BaseException | None) -> KeyboardInterrupt | None:
    """Ctrl-C or SIGTERM, also when it arrived inside compiled code and comes back wrapped (numba then
    raises SystemError with the KeyboardInterrupt as its context)."""
    seen = 0
    while error is not None and seen < 10:
        if isinstance(error, KeyboardInterrupt):
            return error
        error, seen = error.__cause__ or error.__context__, seen + 1
    return None


def _run(argv: list[str] | None) -> int:
    from .commands.common import EXIT_USAGE
    from .config import ConfigError
    from .episodes import EvaluationError
    from .sim.bridge import BridgeError
    from .sim.network import NetworkError

    args = build_parser().parse_args(argv)
    try:
        return args.func(args)
    except (ConfigError, NetworkError, BridgeError, EvaluationError, OSError) as error:
        print(f"mach3-sumo: error: {error}", file=sys.stderr)
        return EXIT_USAGE


if __name__ == "__main__":
    sys.exit(main())

"""The commands of `mach3-sumo`, one module each: `register(subparsers)` adds its sub-parser (the handler as
`func`) and `cmd_*(args) -> int` runs it. `common` holds what they share: the parser class, the option
types, the scenario options, the configuration and the checks made before anything runs.

Every module imports only the standard library and `common` at its top; the rest is imported inside the
command, so that `mach3-sumo --help` starts fast."""

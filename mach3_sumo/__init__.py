"""mach3-sumo: the MACH3 hierarchical multi-agent driving stack (HLL policy, Frenet lattice MLL, LQR LLL)
co-simulated with SUMO. See README.md; the entry point is `mach3_sumo.cli:main`."""

__version__ = "0.1.0"

"""Results: the KPIs of per-AV records (`kpi`), the result writer of a run folder (`writer`), the tables
of several runs (`tables`) and where a result comes from (`provenance`)."""

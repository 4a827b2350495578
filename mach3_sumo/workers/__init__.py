"""Episodes spread over processes (`pool`) or a Ray cluster (`ray_runner`), and processes that end with their
parent (`processes`)."""

good(q3).

good(q1).
good(q2).

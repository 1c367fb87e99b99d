good(p1).
good(p2).
good(p3).
good(p4).
good(p5).
good(p6).

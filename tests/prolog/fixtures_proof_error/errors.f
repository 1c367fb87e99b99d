fine(a).
fine(b).

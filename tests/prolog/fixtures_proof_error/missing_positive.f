fine(e).
fine(a).

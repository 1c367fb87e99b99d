flag(o1).
flag(o2).
flag(o3).

dot(p11).
dot(p12).
dot(p21).
dot(p23).
dot(p31).
dot(p41).

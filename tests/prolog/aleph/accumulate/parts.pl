% Objects and their parts, shared by dot.b and flag.b.
has(o1, p11). has(o1, p12).
has(o2, p21). has(o2, p22). has(o2, p23).
has(o3, p31). has(o3, p32).
has(o4, p41). has(o4, p42).
has(o5, p51). has(o5, p52).
has(o6, p61). has(o6, p62).
colour(p11, red). shape(p11, round). colour(p12, red). shape(p12, round).
colour(p21, red). shape(p21, round). colour(p22, blue). shape(p22, square). colour(p23, red). shape(p23, round).
colour(p31, red). shape(p31, round). colour(p32, red). shape(p32, round).
colour(p41, red). shape(p41, round). colour(p42, red). shape(p42, square).
colour(p51, blue). shape(p51, round). colour(p52, red). shape(p52, round).
colour(p61, red). shape(p61, square). colour(p62, blue). shape(p62, round).

% The animals problem of ../animals in ALEPH's one-file module form.
:- use_module(library(aleph)).
:- aleph.
:- aleph_set(i, 2).
:- modeh(1, class(+animal, #class)).
:- modeb(1, has_covering(+animal, #covering)).
:- modeb(1, has_legs(+animal, #nat)).
:- modeb(1, has_milk(+animal)).
:- modeb(1, has_gills(+animal)).
:- modeb(1, has_lungs(+animal)).
:- modeb(1, has_eggs(+animal)).
:- modeb(1, habitat(+animal, #habitat)).
:- determination(class/2, has_covering/2).
:- determination(class/2, has_legs/2).
:- determination(class/2, has_milk/1).
:- determination(class/2, has_gills/1).
:- determination(class/2, has_lungs/1).
:- determination(class/2, has_eggs/1).
:- determination(class/2, habitat/2).

:- begin_bg.
class(mammal). class(fish). class(reptile). class(bird).
animal(A) :- has_legs(A, _).

a(dog,       hair,     4, yes, no,  yes, no,  land).
a(dolphin,   none,     0, yes, no,  yes, no,  water).
a(platypus,  hair,     2, yes, no,  yes, yes, water).
a(bat,       hair,     2, yes, no,  yes, no,  air).
a(trout,     scales,   0, no,  yes, no,  yes, water).
a(herring,   scales,   0, no,  yes, no,  yes, water).
a(shark,     none,     0, no,  yes, no,  yes, water).
a(eel,       none,     0, no,  yes, no,  yes, water).
a(lizard,    scales,   4, no,  no,  yes, yes, land).
a(crocodile, scales,   4, no,  no,  yes, yes, water).
a(snake,     scales,   0, no,  no,  yes, yes, land).
a(turtle,    scales,   4, no,  no,  yes, yes, water).
a(eagle,     feathers, 2, no,  no,  yes, yes, air).
a(penguin,   feathers, 2, no,  no,  yes, yes, water).
a(ostrich,   feathers, 2, no,  no,  yes, yes, land).

has_covering(A, C) :- a(A, C, _, _, _, _, _, _).
has_legs(A, L) :- a(A, _, L, _, _, _, _, _).
has_milk(A) :- a(A, _, _, yes, _, _, _, _).
has_gills(A) :- a(A, _, _, _, yes, _, _, _).
has_lungs(A) :- a(A, _, _, _, _, yes, _, _).
has_eggs(A) :- a(A, _, _, _, _, _, yes, _).
habitat(A, H) :- a(A, _, _, _, _, _, _, H).
:- end_bg.

:- begin_in_pos.
class(dog, mammal).
class(dolphin, mammal).
class(platypus, mammal).
class(bat, mammal).
class(trout, fish).
class(herring, fish).
class(shark, fish).
class(eel, fish).
class(lizard, reptile).
class(crocodile, reptile).
class(snake, reptile).
class(turtle, reptile).
class(eagle, bird).
class(penguin, bird).
class(ostrich, bird).
:- end_in_pos.

:- begin_in_neg.
class(dog, fish).
class(dog, reptile).
class(dog, bird).
class(dolphin, fish).
class(dolphin, reptile).
class(dolphin, bird).
class(platypus, fish).
class(platypus, reptile).
class(platypus, bird).
class(bat, fish).
class(bat, reptile).
class(bat, bird).
class(trout, mammal).
class(trout, reptile).
class(trout, bird).
class(herring, mammal).
class(herring, reptile).
class(herring, bird).
class(shark, mammal).
class(shark, reptile).
class(shark, bird).
class(eel, mammal).
class(eel, reptile).
class(eel, bird).
class(lizard, mammal).
class(lizard, fish).
class(lizard, bird).
class(crocodile, mammal).
class(crocodile, fish).
class(crocodile, bird).
class(snake, mammal).
class(snake, fish).
class(snake, bird).
class(turtle, mammal).
class(turtle, fish).
class(turtle, bird).
class(eagle, mammal).
class(eagle, fish).
class(eagle, reptile).
class(penguin, mammal).
class(penguin, fish).
class(penguin, reptile).
class(ostrich, mammal).
class(ostrich, fish).
class(ostrich, reptile).
:- end_in_neg.

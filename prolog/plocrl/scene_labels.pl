:- module(plocrl_scene_labels,
          [ region_objects/2,           % +Scene, -Pairs
            region_objects/3,           % +Scene, +Options, -Pairs
            region_boxes/3,             % +Scene, +Boxes, -Pairs
            scene_frame_boxes/3         % +Scene, +Boxes, -FrameBoxes
          ]).
:- autoload(library(error), [must_be/2, type_error/2, domain_error/2]).
:- autoload(library(lists), [nth0/3, last/2]).
:- autoload(library(apply), [maplist/3, maplist/4, include/3]).
:- autoload(library(option), [option/2, option/3]).
:- autoload(library(plocrl), [scene_id/2, segment/2]).
:- autoload(library(plocrl/baseline_native),
            [region_objects_native/3, region_boxes_native/3]).

/** <module> Scene labelling from annotations: point labels and boxes

The regions of a scene that shows several objects, assigned to the
annotated objects:

  - labelled PCD scenes (modified OSD): a point's object is its `label`
    divided by 10 (labels 1..9 are the table, object 0; 20..29 the first
    object, object 2; ...); a region belongs to the object that holds
    most of its points (cpp/core/point_labels.hpp).
  - scenes with boxes (UW RGB-D Scenes' bboxes.csv, as
    library(plocrl/dataset)'s read_boxes_csv/2 gives them): a region
    belongs to the box that holds more than half of its pixels, else to
    none.

Pairs are `Region-Owner` in segmentation order, Owner `object(Class,
Object)` or `none`, as library(plocrl/labelling)'s object_examples/3
takes them. The scene must be registered (library(plocrl)); its regions
are those segment/2 gives.
*/

%!  region_objects(+Scene, -Pairs) is det.
%!  region_objects(+Scene, +Options, -Pairs) is det.
%
%   Pairs is a list r(Id, N)-Owner for the labelled PCD scene Scene (a
%   handle or id). Without class(C), Owner is the object number (label //
%   divisor), or `none` for a region without labelled points. Options:
%
%     - divisor(D): the object label divisor (default 10).
%     - class(C): Owner is `object(C, K)`, and `none` for the table
%       objects.
%     - table_objects(Ks): the objects that are the table (default [0]),
%       used with class(C).
%
%   ==
%   ?- scene_register(learn0, '../shared/data/osd/learn/learn0.pcd', []),
%      region_objects(learn0, [class(box)], Ps).
%   Ps = [r(learn0,1)-none, r(learn0,2)-object(box,3), ...].
%   ==
%   @error domain_error(scene_file, File) for a file without a `label`
%          field, or not a PCD.
%   @error existence_error(scene, Id) for an unregistered scene.
region_objects(Scene, Pairs) :-
    region_objects(Scene, [], Pairs).

region_objects(Scene, Options, Pairs) :-
    must_be(list, Options),
    scene_id(Scene, Id),
    option(divisor(D), Options, 10),
    must_be(positive_integer, D),
    option(table_objects(Table), Options, [0]),
    must_be(list(integer), Table),
    region_objects_native(Id, D, Objects),
    segment(Id, Regions),
    (   option(class(C), Options)
    ->  must_be(atom, C),
        maplist(class_owner(C, Table), Objects, Owners)
    ;   maplist(object_owner, Objects, Owners)
    ),
    maplist([R, O, R-O]>>true, Regions, Owners, Pairs).

object_owner(-1, none) :- !.
object_owner(K, K).

class_owner(_, _, -1, none) :- !.
class_owner(_, Table, K, none) :- memberchk(K, Table), !.
class_owner(C, _, K, object(C, K)).

%!  region_boxes(+Scene, +Boxes, -Pairs) is det.
%
%   Pairs is a list r(Id, N)-Owner, Owner `object(Category, Instance)`
%   for the box (box(Frame, Category, Instance, Top, Bottom, Left, Right),
%   1-based inclusive full-frame pixels) that holds more than half of the
%   region's pixels, else `none`. Every box given is used, whatever its
%   frame: pass the scene's own (scene_frame_boxes/3). A region may fall in
%   two overlapping boxes; the one holding more pixels wins, the earlier on
%   a tie.
%   @error type_error(box, B) for another term in Boxes.
region_boxes(Scene, Boxes, Pairs) :-
    must_be(list, Boxes),
    scene_id(Scene, Id),
    maplist(pixel_box, Boxes, Bs),
    region_boxes_native(Id, Bs, Owners0),
    segment(Id, Regions),
    maplist(box_owner(Boxes), Owners0, Owners),
    maplist([R, O, R-O]>>true, Regions, Owners, Pairs).

pixel_box(B, b(T, Bo, L, R)) :-
    (   B = box(_, C, _, T, Bo, L, R), atom(C),
        integer(T), integer(Bo), integer(L), integer(R)
    ->  true
    ;   type_error(box, B)
    ).

box_owner(_, -1, none) :- !.
box_owner(Boxes, I, object(C, In)) :-
    nth0(I, Boxes, box(_, C, In, _, _, _, _)).

%!  scene_frame_boxes(+Scene, +Boxes, -FrameBoxes) is det.
%
%   The boxes of Boxes whose frame is the scene's frame number: the last
%   `_`-separated part of its id (`table_1_60` is frame 60).
%   @error domain_error(frame_scene_id, Id) when that part is no number.
scene_frame_boxes(Scene, Boxes, FrameBoxes) :-
    scene_id(Scene, Id),
    must_be(list, Boxes),
    atomic_list_concat(Parts, '_', Id),
    last(Parts, Last),
    (   atom_number(Last, Frame), integer(Frame)
    ->  true
    ;   domain_error(frame_scene_id, Id)
    ),
    include([box(F, _, _, _, _, _, _)]>>(F =:= Frame), Boxes, FrameBoxes).

%@ ?- scene_register(table_1_60, 'data/uw-scenes/table_1/table_1_60_depth.png',
%@                   [camera(kinect)]),
%@    read_boxes_csv('../shared/data/uw-scenes/table_1/bboxes.csv', All),
%@    scene_frame_boxes(table_1_60, All, Bs), region_boxes(table_1_60, Bs, Ps),
%@    include([_-O]>>(O \== none), Ps, InBoxes), length(InBoxes, N).
%@ N = 13.

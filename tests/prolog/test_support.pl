% Tests of library(plocrl/support) on real crops and frames: the roles,
% object_regions/3 and its fallbacks, the relations to the support, the
% error contract, and that the classification is computed once per loaded
% scene.
:- use_module(library(plunit)).
:- use_module(library(plocrl)).
:- use_module(library(plocrl/support)).
:- use_module(plocrl/support).

test_support :-
    run_tests([plocrl_support]).

:- initialization(use_temp_cache(_)).

fresh :-
    plocrl_flush_cache,
    support_flush.

roles(Id, Roles) :-
    segment(Id, Rs),
    maplist(region_role, Rs, Roles).

count(X, L, N) :-
    aggregate_all(count, member(X, L), N).

% Crops whose table and room show (looked at in the label pictures).
cereal(Id) :- open_object('cereal_box/cereal_box_1/cereal_box_1_1_11', Id).
bottle(Id) :- open_object('water_bottle/water_bottle_2/water_bottle_2_1_101', Id).
mug(Id)    :- open_object('coffee_mug/coffee_mug_1/coffee_mug_1_1_10', Id).

tilt(Id, Degrees) :-
    support_scene(Id, Info),
    Info.up = up(_, Y, _),
    Degrees is acos(-Y) * 180 / pi.

% Flush in every test's setup so that test order never matters (as
% test_plocrl_features.pl does).
user:term_expansion((test(Name) :- Body), (test(Name, [setup(fresh)]) :- Body)).
user:term_expansion((test(Name, Opts0) :- Body), (test(Name, [setup(fresh)|Opts0]) :- Body)) :-
    is_list(Opts0),
    \+ memberchk(setup(_), Opts0).

:- begin_tests(plocrl_support).

test(cereal_box_roles) :-
    cereal(Id),
    roles(Id, Roles),
    length(Roles, 58),
    count(support, Roles, S), assertion(S >= 2),
    count(background, Roles, B), assertion(B >= 5),
    count(object, Roles, O), assertion(O >= 30).

test(table_found_under_crops, [forall(member(Crop, [cereal, bottle]))]) :-
    call(Crop, Id),
    support_scene(Id, Info),
    assertion(Info.seed > 0),
    assertion(support(r(Id, Info.seed))),
    tilt(Id, T),
    assertion(T > 15), assertion(T < 35).

test(object_regions_keeps_order) :-
    cereal(Id),
    segment(Id, Rs),
    object_regions(Id, Rs, Os),
    include(object_region, Rs, Expected),
    assertion(Os == Expected),
    length(Os, N),
    assertion(N >= 30), assertion(N < 58),
    reverse(Rs, Back),
    object_regions(Id, Back, OsBack),
    reverse(Os, OsReversed),
    assertion(OsBack == OsReversed).

test(masked_crop_keeps_everything) :-
    mug(Id),
    segment(Id, Rs),
    object_regions(Id, Rs, Os),
    assertion(Os == Rs),
    support_scene(Id, Info),
    assertion(Info.seed == 0),
    Rs = [R|_],
    assertion(\+ support_height(R, _)),
    assertion(\+ height_above_support(R, _)),
    assertion(\+ on_support(R)).

test(fallback_without_objects) :-
    cereal(Id),
    segment(Id, Rs),
    include(background, Rs, Bs), Bs = [B|_],
    include(support, Rs, Ss), Ss = [S|_],
    % only background and support: the background is kept
    object_regions(Id, [S, B], O1),
    assertion(O1 == [B]),
    % only support: all of it is kept
    object_regions(Id, Ss, O2),
    assertion(O2 == Ss),
    object_regions(Id, [], O3),
    assertion(O3 == []).

test(heights_and_angles) :-
    cereal(Id),
    support_scene(Id, Info),
    Seed = r(Id, Info.seed),
    support_height(Seed, H0),
    assertion(abs(H0) < 0.01),
    height_above_support(Seed, '0 ± 2.5 cm'),
    angle_to_support(Seed, '0 ± 15'),
    % the box's largest face stands upright on the table
    segment(Id, Rs),
    include(object_region, Rs, Os),
    aggregate_all(max(P, R), ( member(R, Os), region_feature(R, point_count, P) ), max(_, Big)),
    support_height(Big, H),
    assertion(H > 0.03), assertion(H < 0.3),
    height_above_support(Big, Bin),
    height_bin(Bin),
    assertion(on_support(Big)),
    angle_to_support(Big, A),
    assertion(memberchk(A, ['67.5 ± 15', '90 ± 15', '112.5 ± 15'])),
    % background regions are not on the support
    include(background, Rs, [Bg|_]),
    assertion(\+ on_support(Bg)).

test(bound_bins_checked) :-
    cereal(Id),
    support_scene(Id, Info),
    Seed = r(Id, Info.seed),
    assertion(\+ height_above_support(Seed, '10 ± 2.5 cm')),
    catch(height_above_support(Seed, nonsense), E1, true),
    assertion(E1 = error(domain_error(height_bin, nonsense), _)),
    catch(height_above_support(Seed, 3), E2, true),
    assertion(E2 = error(type_error(height_bin, 3), _)),
    catch(angle_to_support(Seed, nonsense), E3, true),
    assertion(E3 = error(domain_error(anglebin, nonsense), _)).

test(height_bins_enumerate) :-
    findall(B, height_bin(B), Bs),
    length(Bs, 13),
    Bs = ['-10 ± 2.5 cm'|_],
    last(Bs, '50 ± 2.5 cm').

test(desk_top_is_support) :-
    open_table(60, Id),
    support_scene(Id, Info),
    Desk = r(Id, Info.seed),
    assertion(support(Desk)),
    region_feature(Desk, point_count, P),
    assertion(P > 30000),
    tilt(Id, T),
    assertion(T > 15), assertion(T < 45).

test(errors) :-
    cereal(Id),
    mug(Other),
    catch(object_regions(Id, foo, _), E1, true),
    assertion(E1 = error(type_error(list, foo), _)),
    catch(object_regions(Id, [r(Other, 1)], _), E2, true),
    assertion(E2 = error(domain_error(region_of_scene(Id), r(Other, 1)), _)),
    catch(object_regions(Id, [_], _), E3, true),
    assertion(E3 = error(instantiation_error, _)),
    catch(object_regions(Id, [r(Id, 999)], _), E4, true),
    assertion(E4 = error(existence_error(region, r(Id, 999)), _)),
    catch(support(r(Id, 999)), E5, true),
    assertion(E5 = error(existence_error(region, r(Id, 999)), _)),
    catch(support(foo), E6, true),
    assertion(E6 = error(type_error(region, foo), _)),
    catch(support(r(no_such_scene_here, 1)), E7, true),
    assertion(E7 = error(existence_error(scene, no_such_scene_here), _)).

test(computed_once_per_loaded_scene) :-
    cereal(Id),
    support_statistics(C0, _),
    ignore(support(r(Id, 1))),
    support_statistics(C1, _),
    assertion(C1 =:= C0 + 1),
    segment(Id, Rs),
    object_regions(Id, Rs, _),
    forall(member(R, Rs), ignore(on_support(R))),
    support_statistics(C2, _),
    assertion(C2 =:= C1),
    % a scene dropped from the cache is classified again when it is back
    plocrl_flush_cache,
    object_regions(Id, Rs, _),
    support_statistics(C2b, _),
    assertion(C2b =:= C2 + 1),
    % the same id segmented under other options is classified again
    object_frame('cereal_box/cereal_box_1/cereal_box_1_1_11', Path),
    scene_open(Path, _, [min_region_base(40), id(Id)]),
    segment(Id, Rs40),
    length(Rs40, N40),
    assertion(N40 < 58),
    object_regions(Id, Rs40, Os40),
    support_statistics(C3, _),
    assertion(C3 =:= C2b + 1),
    length(Os40, No40),
    assertion(No40 < N40),
    maplist(region_role, Rs40, Roles40),
    length(Roles40, N40).

:- end_tests(plocrl_support).

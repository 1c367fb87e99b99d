% Tests of library(plocrl/scenes): opening, the registry and manifests,
% lazy resolution of region terms, options and file errors.
:- use_module(library(plunit)).
:- use_module(library(plocrl)).
:- use_module(plocrl/support).
:- use_module(library(filesex), [copy_file/2, directory_file_path/3]).

test_plocrl_scenes :-
    run_tests([plocrl_scenes, plocrl_scene_errors]).

:- initialization(use_temp_cache(_)).

fresh :-
    plocrl_flush_cache,
    plocrl_reset_cache_statistics.

fixture(Name, Path) :-
    source_file(fixture(_, _), Here),
    file_directory_name(Here, Dir),
    directory_file_path(Dir, plocrl, FixtureDir),
    directory_file_path(FixtureDir, Name, Path).

% The number of points in all regions of a scene.
region_points_(Id, Total) :-
    segment(Id, Rs),
    aggregate_all(sum(C), ( member(R, Rs), region_feature(R, point_count, C) ), Total).

% A message term as the text print_message/2 would show.
message_to_codes(Term, Text) :-
    phrase(prolog:message(Term), Lines),
    with_output_to(string(Text), print_message_lines(current_output, '', Lines)).

% A fresh temporary folder, removed at halt.
temp_dir(Dir) :-
    tmp_file(plocrl_scenes, Dir),
    make_directory(Dir),
    at_halt(catch(delete_directory_and_contents(Dir), _, true)).

:- begin_tests(plocrl_scenes, [setup(fresh)]).

test(id_from_file_name, [true(Id == table_1_60)]) :-
    table_frame(60, F),
    scene_open(F, S, []),
    scene_id(S, Id).

test(id_option, [true(Id == my_desk)]) :-
    table_frame(60, F),
    scene_open(F, S, [id(my_desk)]),
    scene_id(S, Id),
    segment(my_desk, Rs),
    Rs = [r(my_desk, 1)|_].

% A frame whose planes are all below the minimum region size has no region:
% segment/2 gives the empty list, it does not fail.
test(frame_without_regions, [true(Rs-C == []-0)]) :-
    getenv('PLOCRL_SHARED', Shared),
    atom_concat(Shared, '/data/uw-objects/ball/ball_1/ball_1_1_10_depthcrop.png', F),
    scene_open(F, S, [id(empty_ball), min_region_base(100000)]),
    segment(S, Rs),
    scene_region_count(S, C).

test(registered_scene_resolves_on_first_use) :-
    table_frame(120, F),
    scene_register(t120, F, [camera(kinect)]),
    plocrl_cache_statistic(misses, M0),
    obb_ratio12(r(t120, 1), _),      % loads and segments
    plocrl_cache_statistic(misses, M1),
    assertion(M1 =:= M0 + 1),
    obb_ratio12(r(t120, 2), _),      % cached
    plocrl_cache_statistic(misses, M1).

test(registry_lists_file_and_options) :-
    table_frame(120, F),
    scene_register(t120_step2, F, [step(2), angle(15), camera(kinect)]),
    scene_registered(t120_step2, File, Options),
    assertion(File == F),
    assertion(Options == [camera(kinect), xstep(2), ystep(2), angle(15.0)]).

test(options_change_the_segmentation) :-
    table_frame(60, F),
    scene_register(t60_full, F, []),
    scene_register(t60_step2, F, [step(2)]),
    region_points_(t60_full, C1),
    region_points_(t60_step2, C2),
    % a quarter of the pixels: about a quarter of the points in regions
    Ratio is C2 / C1,
    assertion(( Ratio > 0.15, Ratio < 0.4 )).

test(reregister_with_other_options_drops_the_cache) :-
    table_frame(60, F),
    scene_register(t60_re, F, []),
    scene_region_count(t60_re, _),
    plocrl_cache_statistic(misses, M0),
    scene_register(t60_re, F, []),           % same: still cached
    scene_region_count(t60_re, _),
    plocrl_cache_statistic(misses, M0),
    scene_register(t60_re, F, [step(3)]),    % other options: reloaded
    scene_region_count(t60_re, _),
    plocrl_cache_statistic(misses, M1),
    assertion(M1 =:= M0 + 1).

test(unregister, [error(existence_error(scene, t60_gone))]) :-
    table_frame(60, F),
    scene_register(t60_gone, F, []),
    scene_unregister(t60_gone),
    segment(t60_gone, _).

test(manifest_registers_scenes) :-
    temp_dir(Dir),
    table_frame(60, F60),
    directory_file_path(Dir, 'copy_depth.png', Copy),
    copy_file(F60, Copy),
    object_frame('coffee_mug/coffee_mug_1/coffee_mug_1_1_10', Mug),
    directory_file_path(Dir, 'scenes.pl', Manifest),
    setup_call_cleanup(
        open(Manifest, write, Out, [encoding(utf8)]),
        ( format(Out, '~q.~n', [scene(m_rel, 'copy_depth.png', [camera(kinect)])]),
          format(Out, '~q.~n', [scene(m_mug, Mug, [min_region_base(10)])])
        ),
        close(Out)),
    load_scene_manifest(Manifest),
    scene_registered(m_rel, RelFile, _),
    assertion(RelFile == Copy),
    scene_registered(m_mug, Mug, [min_region_base(10.0)]),
    segment(m_mug, Rs),
    assertion(Rs = [r(m_mug, 1)|_]),
    % the copy has the same content: same regions as the original
    scene_register(m_orig, F60, [camera(kinect)]),
    segment(m_rel, A), length(A, NA),
    segment(m_orig, B), length(B, NB),
    assertion(NA == NB).

test(manifest_with_bad_entry, [error(domain_error(manifest_entry, scene(x)))]) :-
    temp_dir(Dir),
    directory_file_path(Dir, 'bad.pl', Manifest),
    setup_call_cleanup(open(Manifest, write, Out),
                       format(Out, 'scene(x).~n', []),
                       close(Out)),
    load_scene_manifest(Manifest).

test(utf8_id_and_path, [true(Text == '<plocrl_scene>(bürö_1)')]) :-
    temp_dir(Dir),
    table_frame(60, F),
    directory_file_path(Dir, 'büro_depth.png', Copy),
    copy_file(F, Copy),
    scene_open(Copy, S, [id('bürö_1')]),
    format(atom(Text), '~w', [S]),
    scene_registered('bürö_1', Copy, []),
    segment(S, [r('bürö_1', 1)|_]),
    scene_open(Copy, S2, []),
    scene_id(S2, Id2),
    % the core makes a plain atom of the file name (scene_id.hpp)
    assertion(( atom_codes(Id2, Cs),
                forall(member(C, Cs), code_type(C, csym)) )).

test(organized_pcd) :-
    shared_file('data/osd/learn/learn3.pcd', F),
    scene_open(F, S, []),
    scene_id(S, Id),
    assertion(Id == learn3),
    segment(S, Rs),
    length(Rs, N),
    assertion(N >= 2),
    all_answers(Rs, Answers),
    assertion(memberchk(n_of_parts(Rs, N), Answers)).

test(object_crop_with_loc) :-
    open_object('coffee_mug/coffee_mug_1/coffee_mug_1_1_10', Id),
    assertion(Id == coffee_mug_1_1_10),
    segment(Id, Rs),
    assertion(Rs \== []),
    all_answers(Rs, Answers),
    assertion(Answers \== []).

% The segment tool on table_1_60 (camera kinect): 34 regions with the
% defaults, 44 with --preset kinect_far.
test(preset_kinect_far_is_radius_7_factor_12) :-
    table_frame(60, F),
    scene_register(t60_default, F, [camera(kinect)]),
    scene_register(t60_far, F, [camera(kinect), preset(kinect_far)]),
    scene_register(t60_r7f12, F, [camera(kinect), normal_radius(7), distance_factor(12)]),
    scene_register(t60_preset_default, F, [preset(default)]),
    scene_region_count(t60_default, D),
    scene_region_count(t60_far, P),
    scene_region_count(t60_r7f12, E),
    scene_region_count(t60_preset_default, PD),
    assertion(D == 34),
    assertion(P == 44),
    assertion(E == P),
    assertion(PD == D),
    % the preset also back-fills (segment_presets.hpp): the same regions,
    % each holding at least its grown points, more in all
    findall(N, ( segment(t60_far, Rs), member(R, Rs), region_feature(R, point_count, N) ), PN),
    findall(N, ( segment(t60_r7f12, Rs), member(R, Rs), region_feature(R, point_count, N) ), EN),
    assertion(maplist([A, B]>>(A >= B), PN, EN)),
    region_points_(t60_far, PP),
    region_points_(t60_r7f12, EP),
    assertion(PP > EP).

% Explicit values win over the preset's, in either order of the list.
test(explicit_values_win_over_the_preset) :-
    table_frame(60, F),
    scene_register(t60_far_r3f4, F, [preset(kinect_far), normal_radius(3), distance_factor(4)]),
    scene_register(t60_r3f4_far, F, [normal_radius(3), distance_factor(4), preset(kinect_far)]),
    scene_region_count(t60_far_r3f4, C1),
    scene_region_count(t60_r3f4_far, C2),
    assertion(C1 == 34),
    assertion(C2 == 34).

test(preset_options_listed) :-
    table_frame(60, F),
    scene_register(t60_listed, F, [distance_factor(12), preset(kinect_far), normal_radius(7)]),
    scene_registered(t60_listed, _, Options),
    assertion(Options == [preset(kinect_far), normal_radius(7), distance_factor(12.0)]).

% One id, one registry: the preset and the default segmentation each come
% back right, from memory and from the disk cache (different keys).
test(preset_and_default_do_not_share_a_cache_entry) :-
    table_frame(60, F),
    scene_register(t60_swap, F, []),
    scene_region_count(t60_swap, D1),
    scene_register(t60_swap, F, [preset(kinect_far)]),
    scene_region_count(t60_swap, P1),
    assertion(D1-P1 == 34-44),
    plocrl_flush_cache,
    plocrl_cache_statistic(disk_hits, H0),
    scene_register(t60_swap, F, []),
    scene_region_count(t60_swap, D2),
    scene_register(t60_swap, F, [preset(kinect_far)]),
    scene_region_count(t60_swap, P2),
    plocrl_cache_statistic(disk_hits, H1),
    assertion(D2-P2 == 34-44),
    assertion(H1 =:= H0 + 2).

% The minimum region base fits the input kind when no option sets it: a
% real UW crop (with its _loc.txt) gets the object default 10, through
% scene_open/3 and through the registry alike, with the regions the
% explicit option gives; a full frame keeps the planar 175.
test(crop_gets_the_object_default) :-
    object_frame('ball/ball_1/ball_1_1_10', F),
    scene_open(F, S, [id(ball_default)]),
    scene_input_default(S, Kind, Base),
    assertion(Kind-Base == crop-10.0),
    scene_region_count(S, N),
    assertion(N =:= 21),
    scene_open(F, S10, [id(ball_base10), min_region_base(10)]),
    scene_region_count(S10, N10),
    assertion(N10 =:= N),
    scene_register(ball_lazy, F, []),
    scene_region_count(ball_lazy, NL),
    assertion(NL =:= N).

test(full_frame_keeps_the_planar_default) :-
    table_frame(60, F),
    scene_open(F, S, [id(t60_default)]),
    scene_input_default(S, Kind, Base),
    assertion(Kind-Base == full_frame-175.0),
    scene_region_count(S, N),
    assertion(N =:= 34),
    scene_open(F, S175, [id(t60_base175), min_region_base(175)]),
    scene_region_count(S175, N175),
    assertion(N175 =:= N).

% An explicit option wins over the kind's default; the crop then keeps no
% region, which is a result (the empty list), with a warning.
test(explicit_base_wins_over_the_crop_default) :-
    object_frame('ball/ball_1/ball_1_1_10', F),
    scene_open(F, S, [id(ball_planar), min_region_base(175)]),
    scene_input_default(S, Kind, Base),
    assertion(Kind-Base == crop-175.0),
    segment(S, Rs),
    assertion(Rs == []).

% What a set of scenes got by their kind, for a tool to say once a run:
% only the scenes whose options set no base count.
test(input_defaults_of_a_set) :-
    object_frame('ball/ball_1/ball_1_1_10', B10),
    object_frame('ball/ball_1/ball_1_1_20', B20),
    table_frame(60, T60),
    scene_register(set_b10, B10, []),
    scene_register(set_b20, B20, []),
    scene_register(set_b10_own, B10, [min_region_base(10)]),
    scene_register(set_t60, T60, [camera(kinect)]),
    scene_input_defaults([set_b10-[], set_b20-[], set_b10_own-[min_region_base(10)],
                          set_t60-[camera(kinect)]], Counts),
    assertion(Counts == [count(crop, 10, 2), count(full_frame, 175, 1)]),
    message_to_codes(plocrl(input_defaults(Counts)), Text),
    assertion(Text == "2 frames are UW crops: min region base 10 (object default)\n1 frame is a full frame: min region base 175 (planar default)\n").

% A crop location given as an option makes any depth image a crop.
test(loc_option_makes_a_crop) :-
    object_frame('ball/ball_1/ball_1_1_10', F),
    temp_dir(Dir),
    directory_file_path(Dir, 'plain.png', Copy),
    copy_file(F, Copy),
    atom_concat(Stem, '_depthcrop.png', F),
    atom_concat(Stem, '_loc.txt', Loc),
    scene_open(Copy, S, [id(plain_crop), loc(Loc)]),
    scene_input_default(S, Kind, Base),
    assertion(Kind-Base == crop-10.0),
    scene_region_count(S, N),
    assertion(N =:= 21).

:- end_tests(plocrl_scenes).

:- begin_tests(plocrl_scene_errors, [setup(fresh)]).

test(missing_file, [error(existence_error(file, 'no/such/frame.png'))]) :-
    scene_open('no/such/frame.png', _, []).

test(missing_file_registered, [error(existence_error(file, 'no/such/frame.png'))]) :-
    scene_register(nope, 'no/such/frame.png', []).

test(file_deleted_after_registration, [error(existence_error(file, Copy), _)]) :-
    temp_dir(Dir),
    table_frame(60, F),
    directory_file_path(Dir, 'gone_depth.png', Copy),
    copy_file(F, Copy),
    scene_register(gone, Copy, []),
    delete_file(Copy),
    obb_ratio12(r(gone, 1), _).

test(truncated_png, [error(domain_error(scene_file, F), context(_, Message))]) :-
    fixture('truncated_depth.png', F),
    scene_open(F, _, []),
    assertion(sub_string(Message, _, _, _, "truncated")).

test(failed_open_leaves_nothing_registered) :-
    fixture('truncated_depth.png', F),
    catch(scene_open(F, _, [id(broken)]), error(domain_error(scene_file, _), _), true),
    \+ scene_registered(broken, _, _).

test(unregistered_is_not_registered, [fail]) :-
    scene_registered(never_registered, _, _).

test(not_an_image, [error(domain_error(scene_file, F), context(_, Message))]) :-
    fixture('not_an_image.png', F),
    scene_open(F, _, []),
    assertion(sub_string(Message, _, _, _, "not a PNG")).

test(unknown_option, [error(domain_error(scene_option, colour_depth(2)))]) :-
    table_frame(60, F),
    scene_open(F, _, [colour_depth(2)]).

test(unknown_camera, [error(domain_error(camera, webcam))]) :-
    table_frame(60, F),
    scene_open(F, _, [camera(webcam)]).

test(bad_step, [error(type_error(positive_integer, 0))]) :-
    table_frame(60, F),
    scene_open(F, _, [step(0)]).

test(bad_angle, [error(domain_error(angle_threshold, 200))]) :-
    table_frame(60, F),
    scene_open(F, _, [angle(200)]).

% The error names the preset and the camera, and nothing is left registered.
test(preset_for_the_wrong_camera) :-
    table_frame(60, F),
    catch(scene_register(t60_far_sr, F, [preset(kinect_far), camera(sr3000)]), E, true),
    assertion(subsumes_term(error(domain_error(segmentation_preset, kinect_far), context(_, _)), E)),
    E = error(_, context(_, Message)),
    assertion(sub_string(Message, _, _, _, "sr3000")),
    assertion(\+ scene_registered(t60_far_sr, _, _)).

test(preset_for_the_wrong_camera_open,
     [error(domain_error(segmentation_preset, kinect_far))]) :-
    table_frame(60, F),
    scene_open(F, _, [camera(sr3000), preset(kinect_far), id(t60_far_sr2)]).

test(unknown_preset, [error(domain_error(segmentation_preset, kinect_near))]) :-
    table_frame(60, F),
    scene_open(F, _, [preset(kinect_near)]).

test(preset_not_an_atom, [error(type_error(atom, "kinect_far"))]) :-
    table_frame(60, F),
    scene_open(F, _, [preset("kinect_far")]).

test(normal_radius_out_of_range, [error(domain_error(normal_radius, 16))]) :-
    table_frame(60, F),
    scene_open(F, _, [normal_radius(16)]).

test(normal_radius_zero, [error(domain_error(normal_radius, 0))]) :-
    table_frame(60, F),
    scene_open(F, _, [normal_radius(0)]).

test(normal_radius_not_an_integer, [error(type_error(integer, 7.0))]) :-
    table_frame(60, F),
    scene_open(F, _, [normal_radius(7.0)]).

test(distance_factor_not_positive, [error(domain_error(distance_factor, 0))]) :-
    table_frame(60, F),
    scene_open(F, _, [distance_factor(0)]).

test(distance_factor_not_a_number, [error(type_error(number, twelve))]) :-
    table_frame(60, F),
    scene_open(F, _, [distance_factor(twelve)]).

test(unbound_file, [error(instantiation_error)]) :-
    scene_open(_, _, []).

test(unbound_scene, [error(instantiation_error)]) :-
    segment(_, _).

test(scene_of_wrong_type, [error(type_error(scene, 42))]) :-
    segment(42, _).

test(unknown_scene_id, [error(existence_error(scene, no_such_scene))]) :-
    segment(no_such_scene, _).

test(wrong_camera_for_a_crop, [error(domain_error(scene_file, _), _)]) :-
    % an sr3000 frame is 176x144: a 640x480 image without a loc file is not one
    table_frame(60, F),
    scene_open(F, _, [camera(sr3000), id(t60_sr)]).

:- end_tests(plocrl_scene_errors).

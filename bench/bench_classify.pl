/*  ./plocrl bench classify [--frames N] [--theory DIR]

    What a resident classifier (library(plocrl/classifier)) costs per
    frame, split into its stages, for a 640x480 desk frame of
    ../shared/data/uw-scenes/table_1 with its objects found and
    classified, and for a uw-objects crop classified as one object.

    The theory: trial 1 of the recommended experiment on uw-objects, as
    `./plocrl bench scenes` learns it (bench/bench_theory.pl, out/bench/
    scenes), or the trial folder or .result DIR (--theory), compiled once
    with the scene options it was learned under. The disk cache is off and every frame is a
    new scene, as a camera's frames are. Per frame, in one thread:

      - load: the frame read and back-projected (frame_load_native, the
        load the segmentation does first);
      - segmentation: scene_open/3 and segment/2 (load included) minus
        the load;
      - objects (full frames): the support plane, the regions above it,
        their contacts and groups, the boxes (scene_objects/3), and each
        object's crop, the region set decided on (object_crop_regions/3);
        split into its two parts: support (the support and background
        roles, library(plocrl/support)'s support_scene/2, which
        scene_objects/3 asks for first) and the rest (contacts, groups,
        boxes, crops);
      - features: the first decision on each object computes the
        features its clauses touch (lazily); the second decision on the
        same objects finds them computed; features = first - second;
      - decision: the second decision (every clause proved on every
        object, as the multi-class decision needs).

    Medians over N frames (default 24) of each kind, CPU (the thread's)
    and wall, and the total of one classify_frame/3 call on the same
    frames. Beside them, in the same run, the baseline: the frame
    classified as one region set with classify_file/4 (what `./plocrl
    classify` does with a full frame, all of its regions one example),
    with the ratio. The target is 33 ms per full frame on one core
    (camera rate); the figures say where the time goes. Figures only;
    nothing passes or fails.
*/
:- initialization(main, main).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(yall)).
:- use_module(library(option)).
:- use_module(library(plocrl)).
:- use_module(library(plocrl/classify), [classify_regions/4, classify_file/4, load_theory/2, theory_scene_options/2]).
:- use_module(library(plocrl/objects)).
:- use_module(library(plocrl/objects_native), [frame_load_native/2]).   % timed apart
:- use_module(library(plocrl/support), [support_scene/2]).
:- use_module(library(plocrl/classifier)).
:- use_module(library(plocrl/dataset), [resolve_path/3]).
:- use_module(bench_theory, [bench_theory/5]).

main(Argv) :-
    (   memberchk('--help', Argv) ; memberchk('-h', Argv) ), !,
    format("usage: ./plocrl bench classify [--frames N] [--theory DIR]~n", []).
main(Argv) :-
    (   bench_options(Argv, 24-recommended, NF-Which) -> true
    ;   format(user_error, "bench classify: usage: ./plocrl bench classify [--frames N] [--theory DIR]~n", []),
        halt(2)
    ),
    resolve_path(shared('data/uw-objects'), '.', Objects),
    resolve_path(shared('data/uw-scenes/table_1'), '.', Scenes),
    (   Which == recommended
    ->  resolve_path(project('out/bench/scenes'), '.', Out),
        bench_theory(Objects, Out, _, Theory, SceneOptions)
    ;   load_theory(Which, Theory),
        theory_scene_options(Which, SceneOptions),
        format("theory: ~w~nscene options of the theory: ~q~n", [Which, SceneOptions])
    ),
    plocrl_disable_disk_cache,
    full_frames(Scenes, NF, Fulls),
    crops(Objects, NF, Crops),
    format("~d full frames (table_1), ~d crops (uw-objects); disk cache off, a new scene per frame~n~n",
           [NF, NF]),
    classifier_open(Theory, C, [objects(true)|SceneOptions]),
    classifier_open(Theory, CC, [objects(false)|SceneOptions]),
    % each frame in turn through every way, so that all of them meet the
    % same load of a shared machine
    maplist(full_frame(Theory, SceneOptions, C), Fulls, FullStages, FullCalls, Baseline),
    maplist(crop_frame(Theory, SceneOptions, CC), Crops, CropStages, CropCalls),
    table(FullStages, CropStages, FullCalls, CropCalls, Baseline).

bench_options([], O, O).
bench_options(['--frames', X|T], _-W, O) :-
    atom_number(X, N), integer(N), N > 0,
    bench_options(T, N-W, O).
bench_options(['--theory', D|T], N-_, O) :-
    absolute_file_name(D, A),
    bench_options(T, N-A, O).

full_frame(Theory, SceneOptions, C, File, Stages, Call, Base) :-
    stages(Theory, SceneOptions, objects, File, Stages),
    timed_call(classify_frame_(C), File, Call),
    timed_call(whole_frame(Theory, SceneOptions), File, Base).

crop_frame(Theory, SceneOptions, C, File, Stages, Call) :-
    stages(Theory, SceneOptions, crop, File, Stages),
    timed_call(classify_frame_(C), File, Call).

full_frames(Dir, N, Files) :-
    findall(F, ( between(1, 125, K), K mod 5 =:= 0,
                 format(atom(B), 'table_1_~d_depth.png', [K]),
                 directory_file_path(Dir, B, F), exists_file(F) ), All),
    take(N, All, Files).

% Crops of every class, in turn.
crops(Dir, N, Files) :-
    directory_files(Dir, Cs0), msort(Cs0, Cs1),
    exclude([C]>>sub_atom(C, 0, _, _, '.'), Cs1, Classes),
    findall(Fs, ( member(C, Classes), directory_file_path(Dir, C, CD), exists_directory(CD),
                  directory_files(CD, Is0), msort(Is0, Is),
                  once(( member(Inst, Is), \+ sub_atom(Inst, 0, _, _, '.') )),
                  directory_file_path(CD, Inst, ID),
                  directory_files(ID, Ns0), msort(Ns0, Ns),
                  findall(F, ( member(Nm, Ns), sub_atom(Nm, _, _, 0, '_depthcrop.png'),
                               directory_file_path(ID, Nm, F) ), Fs) ), PerClass),
    interleave(PerClass, All),
    take(N, All, Files).

interleave(Lists, All) :-
    (   exclude(==([]), Lists, Ls), Ls \== []
    ->  maplist([[H|T], H, T]>>true, Ls, Hs, Ts),
        interleave(Ts, Rest),
        append(Hs, Rest, All)
    ;   All = []
    ).

take(N, L, T) :- length(L, Len), K is min(N, Len), length(T, K), append(T, _, L).

% The stages of one frame, CPU and wall seconds.
stages(Theory, SceneOptions, Kind, File, stages(Load, Seg, Objs, Feat, Dec, Sup, Groups)) :-
    t(( scene_open(File, S, SceneOptions), scene_id(S, Id), segment(Id, Rs) ), SegAll),
    t(frame_load_native(Id, _), Load),
    minus(SegAll, Load, Seg),
    (   Kind == objects
    ->  t(support_scene(Id, _), Sup),
        t(( scene_objects(S, Os, []), object_crops(S, Os, Sets) ), Groups),
        plus_pairs(Sup, Groups, Objs)
    ;   Objs = 0-0, Sets = [Rs], Sup = 0-0, Groups = 0-0
    ),
    t(decide_all(Sets, Theory), First),
    t(decide_all(Sets, Theory), Dec),
    minus(First, Dec, Feat),
    scene_unregister(Id).

decide_all(Sets, Theory) :-
    forall(member(Rs, Sets), classify_regions(Rs, Theory, [], _)).

classify_frame_(C, File) :- classify_frame(C, File, _).

whole_frame(Theory, SceneOptions, File) :-
    classify_file(File, Theory, [picture(false)|SceneOptions], classification(_, _, _, _, Ds)),
    memberchk(scene(Id), Ds),
    scene_unregister(Id).

timed_call(G, File, T) :- t(call(G, File), T).

t(G, Cpu-Wall) :-
    statistics(cputime, C0), get_time(W0),
    call(G), !,
    statistics(cputime, C1), get_time(W1),
    Cpu is C1 - C0, Wall is W1 - W0.

minus(C1-W1, C2-W2, C-W) :- C is max(0, C1 - C2), W is max(0, W1 - W2).

plus_pairs(C1-W1, C2-W2, C-W) :- C is C1 + C2, W is W1 + W2.

median(Xs, M) :- msort(Xs, S), length(S, N), N > 0, K is N // 2, nth0(K, S, M).

medians(Pairs, Cpu, Wall) :-
    findall(C, member(C-_, Pairs), Cs), findall(W, member(_-W, Pairs), Ws),
    median(Cs, Cpu), median(Ws, Wall).

stage_column(I, Stages, Pairs) :-
    findall(P, ( member(S, Stages), arg(I, S, P) ), Pairs).

table(Full, Crop, FullCalls, CropCalls, Baseline) :-
    format("median per frame, ms (CPU / wall)~n~n", []),
    format("| stage | 640x480 frame, objects | crop, one object |~n|---|---|---|~n", []),
    forall(nth1(I, [load, segmentation, objects, '- support', '- contacts, groups, boxes, crops',
                    features, decision], Name),
           ( nth1(I, [1, 2, 3, 6, 7, 4, 5], Arg),
             stage_column(Arg, Full, FP), stage_column(Arg, Crop, CP),
             medians(FP, FC, FW), medians(CP, CC, CW),
             format("| ~w | ~1f / ~1f | ~1f / ~1f |~n", [Name, FC*1000, FW*1000, CC*1000, CW*1000]) )),
    maplist([stages(A, B, C, D, E, _, _), T]>>sum_pairs([A, B, C, D, E], T), Full, FullSums),
    maplist([stages(A, B, C, D, E, _, _), T]>>sum_pairs([A, B, C, D, E], T), Crop, CropSums),
    medians(FullSums, FSC, FSW), medians(CropSums, CSC, CSW),
    format("| sum of the stages | ~1f / ~1f | ~1f / ~1f |~n", [FSC*1000, FSW*1000, CSC*1000, CSW*1000]),
    medians(FullCalls, FCC, FCW), medians(CropCalls, CCC, CCW),
    format("| classify_frame/3 | ~1f / ~1f | ~1f / ~1f |~n", [FCC*1000, FCW*1000, CCC*1000, CCW*1000]),
    medians(Baseline, BC, BW),
    format("~nbaseline, the 640x480 frame as one region set (classify_file/4): ~1f / ~1f ms~n",
           [BC*1000, BW*1000]),
    Ratio is BC / max(1.0e-9, FCC),
    format("classify_frame/3 with objects against it (CPU): ~2fx~n", [Ratio]),
    (   FCC =< 0.033 -> Met = met ; Met = 'not met' ),
    format("target: 33 ms CPU per full frame with objects: ~w (~1f ms)~n", [Met, FCC*1000]).

sum_pairs(Ps, C-W) :-
    foldl([C0-W0, C1-W1, C2-W2]>>( C2 is C0 + C1, W2 is W0 + W1 ), Ps, 0-0, C-W).

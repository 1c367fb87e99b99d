:- module(plocrl_report,
          [ write_report/2,             % +Dir, +Options
            experiment_name/2,          % +Dir, -Name
            read_meaning/2              % +Dir, -Meaning
          ]).
:- reexport(report_outcomes,
            [ experiment_outcomes/3,    % +Dir, +Options, -Outcomes
              confusion_matrix/3,       % +Outcomes, -Classes, -Matrix
              confusion_matrix/4        % +Outcomes, +Rule, -Classes, -Matrix
            ]).
:- reexport(report_html,
            [ bar_chart_svg/4,          % +Groups, +Series, +Options, -Svg
              heatmap_svg/4,            % +RowLabels, +ColLabels, +Matrix, -Svg
              html_escape/2             % +Text, -Escaped
            ]).
:- use_module(report_html, [page/8]).
:- use_module(report_outcomes, [theory_items/2, test_files/4, outcome_decisions/2]).
:- autoload(library(error), [must_be/2, existence_error/2]).
:- autoload(library(lists), [member/2, append/3, append/2, nth1/3, list_to_set/2]).
:- autoload(library(apply), [maplist/2, maplist/3, maplist/4, foldl/4, include/3, exclude/3]).
:- autoload(library(option), [option/2, option/3]).
:- use_module(library(plocrl), [load_scene_manifest/1, scene_registered/3]).
:- use_module(library(plocrl/results), [write_file_atomically/2]).
:- use_module(library(plocrl/metrics), [write_table/4]).
:- use_module(library(plocrl/classify), [load_theory/2, classify_regions/4]).
:- use_module(library(plocrl/decision), [decision_tables/3]).
:- use_module(library(plocrl/render), [scene_picture/3]).

/** <module> The HTML report of an experiment folder

write_report/2 reads an experiment folder as library(plocrl/experiment)
leaves it and writes one self-contained page, Dir/report.html, with its
pictures in Dir/report_files/:

  - what the results mean (Dir/experiment.pl: dataset, spec, split,
    trials, seed, settings) and the run's time (Dir/timing.pl);
  - per-class accuracy, precision and recall as bars (inline SVG, the
    weighted means over trials with their standard deviations as whiskers),
    the report's Tables 7.2 and 7.3, the multi-class accuracy per trial;
  - the true multi-class decision of library(plocrl/decision) (one class
    per test example: the firing clause of best Laplace precision on its
    training cover decides; when none fires, the nearest clause by its
    longest provable body prefix, or `unknown`): its multi-class accuracy
    under both rules beside the report's measure, per trial and as mean ±
    sd, its per-class precision and recall beside the binary ones, and its
    confusion matrices (rows: true class, columns: decided class or
    `unknown`; heat maps, each row shaded by its share), the default rule
    first;
  - for a variant of an ablation (folder AblDir/Group/Variant, as
    `./plocrl ablation` lays them out), the group's table AblDir/Group.md:
    every lever alone and together beside the baseline;
  - the rules of each class, per trial, with each clause's training cover
    and, beside it, one training example the clause covers (of the
    class's examples outside that trial's test set, the first in trial
    order that it fires on) with its picture and the regions the clause
    binds there;
  - every false positive and false negative of every (trial, class), each
    with its segmentation picture (regions in the legend's colours, each
    numbered as in the .seg file; for a false positive the regions the
    firing clause bound, by number), linked to the full-size picture, and
    the colour frame beside it when the frame has one (X_crop.png beside
    X_depthcrop.png, X.png beside X_depth.png).

The page is titled with the experiment's name (Dir/name.pl, written by
the runner; the folder's name for a folder without it). A frame's
picture is drawn once, Dir/report_files/Id.png, however many entries
show it, and at most 400 pixels wide (the legend stays legible; the page
shows it smaller and links to it).

The folder layout read: Dir/scenes.pl (scene manifest), Dir/experiment.pl,
Dir/name.pl (`experiment_name(Name).`),
Dir/trial_T/Class.result (result(T, Class, Properties) with tp, fp, fn, tn,
theory(Clauses), clause_stats([clause(P, N, L), ...])), and the test
examples Dir/trial_T/Class/test.f and test.n as the runner wrote them.

The false positives and negatives are found again by proving each trial's
theories on its test examples (the results keep counts only). When the
counts found differ from the saved ones (a proof out of time, or an engine
that proves differently) the page says so beside the table.

The outcomes (every test example decided again) come from
library(plocrl/report_outcomes), the page's HTML and SVG from
library(plocrl/report_html); this module gathers the folder's parts,
draws the pictures and writes the page.
*/

%!  write_report(+Dir, +Options) is det.
%
%   Writes Dir/report.html (or out(File)) atomically, its pictures in
%   report_files/ beside it, and the multi-class decision's tables
%   (decision_*.md and .csv, library(plocrl/decision)'s
%   decision_tables/3) beside it too. Options: out(File); pictures(false)
%   leaves the error lists without pictures; decision_tables(false)
%   writes no tables; time_limit(Seconds) and threads(N) as
%   experiment_outcomes/3; outcomes(Outcomes) reuses outcomes already
%   computed.

write_report(Dir, Options) :-
    must_be(atom, Dir),
    (   exists_directory(Dir) -> true ; existence_error(directory, Dir) ),
    (   option(outcomes(Outcomes), Options) -> true
    ;   experiment_outcomes(Dir, Options, Outcomes)
    ),
    (   option(out(Page), Options) -> true
    ;   directory_file_path(Dir, 'report.html', Page)
    ),
    file_directory_name(Page, PageDir),
    directory_file_path(PageDir, 'report_files', FilesDir),
    make_directory_path(FilesDir),
    option(pictures(Pictures), Options, true),
    must_be(boolean, Pictures),
    error_entries(Outcomes, Entries0),
    rule_examples(Dir, Outcomes, Examples0),
    (   Pictures == true
    ->  entries_pictures(FilesDir, Entries0, Entries, Jobs1),
        entries_pictures(FilesDir, Examples0, Examples, Jobs2),
        append(Jobs1, Jobs2, Jobs0),
        sort(Jobs0, Jobs),                  % one job per frame
        maplist(picture_job, Jobs)
    ;   Entries = Entries0,
        Examples = Examples0
    ),
    experiment_name(Dir, Name),
    read_meaning(Dir, Meaning),
    read_timing(Dir, Timing),
    ablation_table_file(Dir, Ablation),
    write_file_atomically(Page,
                          page(Name, Meaning, Timing, Outcomes, Entries, Examples, Ablation)),
    option(decision_tables(Tables), Options, true),
    must_be(boolean, Tables),
    (   Tables == true -> write_outcome_tables(PageDir, Outcomes) ; true ).

% The decision's tables (library(plocrl/decision)) beside the page, as
% Markdown and CSV, from the decisions the page shows.
write_outcome_tables(Dir, outcomes(Results, Trials)) :-
    outcome_decisions(Trials, Decisions),
    decision_tables(Results, Decisions, Tables),
    forall(member(N-table(H, Rows), Tables),
           ( format(atom(MD), '~w/~w.md', [Dir, N]),
             format(atom(CSV), '~w/~w.csv', [Dir, N]),
             write_table(MD, markdown, H, Rows),
             write_table(CSV, csv, H, Rows) )).

%!  experiment_name(+Dir, -Name) is det.
%
%   The name the runner recorded in Dir/name.pl, else the folder's.
experiment_name(Dir, Name) :-
    directory_file_path(Dir, 'name.pl', F),
    (   exists_file(F),
        catch(read_file_to_terms(F, Terms, []), _, fail),
        memberchk(experiment_name(Name0), Terms), atom(Name0)
    ->  Name = Name0
    ;   file_base_name(Dir, Name)
    ).

%!  read_meaning(+Dir, -Meaning) is det.
%
%   The meaning/N term of Dir/experiment.pl, `none` without one.
read_meaning(Dir, Meaning) :-
    directory_file_path(Dir, 'experiment.pl', F),
    (   exists_file(F), catch(read_file_to_terms(F, [M], []), _, fail)
    ->  Meaning = M
    ;   Meaning = none
    ).

read_timing(Dir, Timing) :-
    directory_file_path(Dir, 'timing.pl', F),
    (   exists_file(F), catch(read_file_to_terms(F, Ts, []), _, fail)
    ->  Timing = Ts
    ;   Timing = []
    ).

% One entry per false positive and false negative:
% error(Kind, Trial, Class, TrueClass, Set, Bindings, Picture, Colour).
error_entries(outcomes(Results, Trials), Entries) :-
    findall(E,
            ( member(trial(T, Es, Bin), Trials),
              member(binary(C, _, _, _, _, FPs, FNs), Bin),
              class_theory(Results, T, C, FPs, Theory),
              (   member(Set, FPs), Kind = fp
              ;   member(Set, FNs), Kind = fn
              ),
              memberchk(example(Set, True, _, Decision, _), Es),
              error_entry(Kind, Theory, True, Set, Decision, T, C, E) ),
            Entries).

% One entry per rule of every (trial, class):
% example(Trial, Class, Index, Set, Bindings, Picture, Colour), Set the
% first training example of the class the rule covers (`none`: none it
% covers), Bindings its body variables' values there. The training
% examples of trial T are the class's test examples of the other trials
% that are not among trial T's.
rule_examples(Dir, outcomes(Results, Trials), Examples) :-
    findall(T-C-Pos,
            ( member(trial(T, _, Bin), Trials),
              member(binary(C, _, _, _, _, _, _), Bin),
              test_files(Dir, T, C, test(C, Pos, _)) ),
            Tests),
    findall(E,
            ( member(result(T, C, Ps), Results),
              theory_items(Ps, Items),
              nth1(I, Items, Item),
              item_clause(Item, Clause),
              training_candidates(Tests, T, C, Cands),
              rule_example(Clause, Cands, T, C, I, E) ),
            Examples).

item_clause(Clause-cover(_, _), Clause) :- !.
item_clause(Clause, Clause).

training_candidates(Tests, T, C, Cands) :-
    (   memberchk(T-C-Own, Tests) -> true ; Own = [] ),
    findall(Set, ( member(T1-C1-Pos, Tests), T1 \== T, C1 == C,
                   member(Set, Pos), \+ memberchk(Set, Own) ), Sets0),
    list_to_set(Sets0, Cands).

rule_example(Clause, Cands, T, C, I, example(T, C, I, Set, Bindings, none, none)) :-
    load_theory(clauses([Clause]), Theory),
    (   member(Set, Cands),
        classify_regions(Set, Theory, [none(unknown), time_limit(2)],
                         decision(Class, _, Bindings, _, _)),
        Class \== unknown
    ->  true
    ;   Set = none, Bindings = []
    ).

% Class C's theory of trial T alone, loaded only when it has false
% positives to explain.
class_theory(_, _, _, [], none) :- !.
class_theory(Results, T, C, _, Theory) :-
    memberchk(result(T, C, Ps), Results),
    theory_items(Ps, Items),
    load_theory(clauses(Items), Theory).

error_entry(fp, Theory, True, Set, decided(D, _), T, C,
            error(fp, T, C, True, Set, Why, none, none)) :- !,
    classify_regions(Set, Theory, [none(unknown)], decision(_, Clause, Bindings, Q, _)),
    Why = fired(Clause, Bindings, Q, D).
error_entry(fn, _, True, Set, decided(D, _), T, C,
            error(fn, T, C, True, Set, decided(D), none, none)).

% Names the pictures of error and rule entries; draw(Id, Pic) and
% copy(Src, Colour) say what is to be drawn or copied, each once a frame.
entries_pictures(FilesDir, Entries0, Entries, Jobs) :-
    maplist(entry_picture(FilesDir), Entries0, Entries, Jobss),
    append(Jobss, Jobs).

entry_picture(FilesDir, error(K, T, C, True, Set, Why, _, _),
              error(K, T, C, True, Set, Why, Pic, Colour), Jobs) :- !,
    set_pictures(FilesDir, Set, Pic, Colour, Jobs).
entry_picture(FilesDir, example(T, C, I, Set, Bs, _, _),
              example(T, C, I, Set, Bs, Pic, Colour), Jobs) :-
    set_pictures(FilesDir, Set, Pic, Colour, Jobs).

set_pictures(FilesDir, Set, Pic, Colour, Jobs) :-
    (   Set = [r(Id, _)|_]
    ->  format(atom(Base), '~w.png', [Id]),
        directory_file_path(FilesDir, Base, Pic),
        (   colour_source(Id, Src)
        ->  format(atom(CBase), '~w_colour.png', [Id]),
            directory_file_path(FilesDir, CBase, Colour),
            Jobs = [draw(Id, Pic), copy(Src, Colour)]
        ;   Colour = none,
            Jobs = [draw(Id, Pic)]
        )
    ;   Pic = none, Colour = none,          % an empty region set, or no example
        Jobs = []
    ).

% Pictures are drawn again on every run (the picture writer renames a
% complete file into place), so a page never shows a stale one. Every
% region is drawn and numbered, without outlines: one picture serves
% every entry of its frame, and the entries name the regions.
picture_job(draw(Id, Pic)) :-
    (   catch(scene_picture(Id, Pic, [outline(false), max_width(400)]), E,
              ( print_message(warning, E), fail ))
    ->  true
    ;   true
    ).
picture_job(copy(Src, Colour)) :-
    atom_concat(Colour, '.tmp', Tmp),
    copy_file(Src, Tmp),
    rename_file(Tmp, Colour).

% The colour companion of the scene's frame (copied beside the pictures).
colour_source(Id, Src) :-
    scene_registered(Id, File, _),
    colour_file(File, Src),
    exists_file(Src).

colour_file(File, Src) :-
    member(Tail-New, ['_depthcrop.png'-'_crop.png', '_depth.png'-'.png']),
    atom_concat(Stem, Tail, File), !,
    atom_concat(Stem, New, Src).

%   An ablation variant's folder is AblDir/Group/Variant and `./plocrl
%   ablation` writes the group's table to AblDir/Group.md
%   (experiments/lib/ablation.pl): the page shows that table, so a variant
%   is seen beside the others and the baseline. `none` elsewhere.
ablation_table_file(Dir, Ablation) :-
    file_directory_name(Dir, GroupDir),
    file_base_name(GroupDir, Group),
    file_directory_name(GroupDir, AblDir),
    file_base_name(AblDir, ablation),
    file_name_extension(Group, md, Base),
    directory_file_path(AblDir, Base, File),
    exists_file(File), !,
    Ablation = file(File).
ablation_table_file(_, none).

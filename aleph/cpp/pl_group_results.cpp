// aleph4pl's group results (group_results.hpp) as a blob, and the walk of
// a clause's examples over them, for aleph/aleph_group_proofs.pl's
// groups_cover/8. Registered in module aleph_native; a results blob
// belongs to the thread whose group cache made it.

#define PROLOG_MODULE "aleph_native"

#include "group_results.hpp"
#include "native_blob.hpp"

#include <SWI-Stream.h>
#include <SWI-cpp2.h>

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <vector>

using plocrl::GroupResults;
using namespace aleph_native;

namespace {

int write_results(IOSTREAM* s, atom_t, int) { return Sfprintf(s, "<aleph_group_results>") >= 0; }

PL_blob_t results_blob = {PL_BLOB_MAGIC, PL_BLOB_NOCOPY, "aleph_group_results", release_holder<GroupResults>,
                          nullptr, write_results, nullptr, nullptr, nullptr, 0, {}, 0, 0, nullptr, 0};

GroupResults& results_of(term_t t) { return get_object<GroupResults>(t, &results_blob, "aleph_group_results"); }

std::int64_t get_int64(term_t t) {
  std::int64_t v;
  if (!PL_get_int64(t, &v)) throw PlTypeError("integer", PlTerm_term_t(t));
  return v;
}

// Argument i of the term t (1 up) as an integer; what names the term in
// the error.
int int_arg(term_t t, int i, term_t scratch, const char* what) {
  if (!PL_get_arg(i, t, scratch)) throw PlDomainError(what, PlTerm_term_t(t));
  return get_int(scratch);
}

bool get_bool(term_t t) {
  static const atom_t true_atom = PL_new_atom("true"), false_atom = PL_new_atom("false");
  atom_t a;
  if (PL_get_atom(t, &a)) {
    if (a == true_atom) return true;
    if (a == false_atom) return false;
  }
  throw PlTypeError("bool", PlTerm_term_t(t));
}

thread_local std::vector<int> handles_scratch, covered_scratch;
// The results this thread's walks decided from the join's tables.
thread_local std::int64_t walk_decided = 0;

}  // namespace

// group_results_new(-Results), group_results_free(+Results): its memory
// released at once; later use raises an existence error.
PREDICATE(group_results_new, 1) { return put_holder(PL_A1, &results_blob, std::make_unique<GroupResults>()); }

PREDICATE(group_results_free, 1) {
  get_holder<GroupResults>(PL_A1.C_, &results_blob, "aleph_group_results").reset();
  return true;
}

// group_results_add(+Results, -Handle): a new record, nothing known.
PREDICATE(group_results_add, 2) { return PL_A2.unify_integer(results_of(PL_A1.C_).add()); }

// group_results_set(+Results, +Handle, +XId, +Proves): Proves true or
// false, the group's result on example XId.
PREDICATE(group_results_set, 4) {
  GroupResults& results = results_of(PL_A1.C_);
  const int h = get_int(PL_A2.C_), xid = get_int(PL_A3.C_);
  const bool proves = get_bool(PL_A4.C_);
  try {
    results.set(h, xid, proves);
  } catch (const std::out_of_range&) {
    throw PlDomainError("aleph_group_record_and_example_id", PL_A2);
  }
  return true;
}

// group_results_ids(+Results, +Handle, +Proves, -XIds): the examples the
// record knows the group proves (Proves true) or does not, ascending.
PREDICATE(group_results_ids, 4) {
  const GroupResults& results = results_of(PL_A1.C_);
  std::vector<int> ids;
  try {
    ids = results.ids(get_int(PL_A2.C_), get_bool(PL_A3.C_));
  } catch (const std::out_of_range&) {
    throw PlDomainError("aleph_group_record", PL_A2);
  }
  term_t list = PL_new_term_ref();
  put_ints(list, ids);
  return PL_unify(PL_A4.C_, list);
}

// group_results_used(+Results, -N): the records that know a result.
PREDICATE(group_results_used, 2) { return PL_A2.unify_integer(results_of(PL_A1.C_).used()); }

// group_results_table(+Results, +Test, +XId, +Chunks): the element join's
// unary table of test Test on example XId; Chunks its bits, 32 at a time,
// lowest first (each an integer in 0..2^32-1).
PREDICATE(group_results_table, 4) {
  GroupResults& results = results_of(PL_A1.C_);
  const int test = get_int(PL_A2.C_), xid = get_int(PL_A3.C_);
  std::vector<std::int64_t> chunks;
  term_t rest = PL_copy_term_ref(PL_A4.C_), item = PL_new_term_ref();
  while (PL_get_list(rest, item, rest)) {
    const std::int64_t c = get_int64(item);
    if (c < 0 || c > 0xffffffffLL) throw PlDomainError("aleph_bit_chunk", PlTerm_term_t(item));
    chunks.push_back(c);
  }
  if (!PL_get_nil(rest)) throw PlTypeError("list", PL_A4);
  std::vector<std::uint64_t> bits((chunks.size() + 1) / 2, 0);
  for (std::size_t i = 0; i < chunks.size(); ++i) bits[i / 2] |= std::uint64_t(chunks[i]) << (32 * (i % 2));
  try {
    results.set_table(test, xid, std::move(bits));
  } catch (const std::out_of_range&) {
    throw PlDomainError("aleph_test_and_example_id", PL_A2);
  }
  return true;
}

// group_results_unary(+Results, +Handle, +Tests): record Handle's group
// is a unary join of the tests Tests (ids as in group_results_table/4,
// in the order they are ANDed): the walk decides it where their tables
// are set.
PREDICATE(group_results_unary, 3) {
  GroupResults& results = results_of(PL_A1.C_);
  const int h = get_int(PL_A2.C_);
  std::vector<int> tests;
  get_ints(PL_A3.C_, tests);
  try {
    results.set_unary(h, std::move(tests));
  } catch (const std::out_of_range&) {
    throw PlDomainError("aleph_group_record", PL_A2);
  } catch (const std::invalid_argument&) {
    throw PlDomainError("aleph_unary_tests", PL_A3);
  }
  return true;
}

// group_walk_decided(-N): the group results that this thread's walks
// (group_split/10) decided from the join's unary tables.
PREDICATE(group_walk_decided, 1) { return PL_unify_int64(PL_A1.C_, walk_decided); }

// group_split(+Results, +Handles, +New, +Ids, +K, +Max, +N0, +XIds, +Match,
// -Result): the examples Ids (a list of example numbers) of a clause
// whose groups have the records Handles, walked in order by
// clause_covers(): the first K are covered by the parent, so only
// Handles' element New (0 up; -1: none) must prove them; the others must
// match the head (Match `any`, or m(F1, ..., Fn) with Fi 1 where the head
// unifies with example i) and be proved by every group. XIds =
// x(XId1, ...) gives each example's id in the records. N0 examples were
// covered before.
// A group's result not known is decided here where it is a unary join
// whose tables are set (GroupResults::decide). Result is
// - done(Covered, N, Rest): walked to the end, or stopped after the count
//   N passed Max, Rest the examples not walked;
// - unknown(G, I, XId, Covered, Tail, N, K1, Is): stopped at example I
//   (id XId), whose result of the group Handles' element G is needed and
//   not known; Covered so far ends in the variable Tail, N and K1 the
//   count and parent examples left at I, Is the list from I on.
PREDICATE(group_split, 10) {
  GroupResults& results = results_of(PL_A1.C_);
  struct CountDecided {  // on every exit, also by an exception
    const GroupResults& results;
    const std::int64_t before;
    ~CountDecided() { walk_decided += results.decided() - before; }
  } count_decided{results, results.decided()};
  std::vector<int>& handles = handles_scratch;
  get_ints(PL_A2.C_, handles);
  const int new_group = get_int(PL_A3.C_);
  if (new_group >= int(handles.size()) || new_group < -1) throw PlDomainError("aleph_new_group_index", PL_A3);
  std::int64_t k = get_int64(PL_A5.C_), n = get_int64(PL_A7.C_);
  const std::int64_t max = get_int64(PL_A6.C_);
  const term_t xids = PL_A8.C_, match = PL_A9.C_;
  bool any = false;
  static const atom_t any_atom = PL_new_atom("any");
  if (atom_t a; PL_get_atom(match, &a)) {
    if (a != any_atom) throw PlDomainError("aleph_head_match", PL_A9);
    any = true;
  }
  std::vector<int>& covered = covered_scratch;
  covered.clear();
  term_t rest = PL_copy_term_ref(PL_A4.C_), item = PL_new_term_ref(), next = PL_new_term_ref(),
         scratch = PL_new_term_ref();
  static const functor_t done3 = PL_new_functor(PL_new_atom("done"), 3);
  static const functor_t unknown8 = PL_new_functor(PL_new_atom("unknown"), 8);
  term_t result = PL_new_term_ref(), list = PL_new_term_ref(), count = PL_new_term_ref();
  for (;;) {
    if (!PL_get_list(rest, item, next)) {
      if (!PL_get_nil(rest)) throw PlTypeError("list", PL_A4);
      break;
    }
    const int i = get_int(item);
    const int xid = int_arg(xids, i, scratch, "aleph_example_xids");
    const bool in_parent = k > 0;
    int missing = -1;
    GroupResults::Known known;
    if (!in_parent && !any && int_arg(match, i, scratch, "aleph_head_match") == 0) {
      known = GroupResults::disproved;
    } else {
      try {
        known = plocrl::clause_covers(results, handles.data(), int(handles.size()), new_group, in_parent, xid, &missing);
      } catch (const std::out_of_range&) {
        throw PlDomainError("aleph_group_record_and_example_id", PL_A2);
      }
    }
    if (known == GroupResults::unknown) {
      term_t a = PL_new_term_refs(8);
      PlCheck(PL_put_integer(a, missing));
      PlCheck(PL_put_integer(a + 1, i));
      PlCheck(PL_put_integer(a + 2, xid));
      PL_put_variable(a + 4);
      put_ints(a + 3, covered, a + 4);
      PlCheck(PL_put_int64(a + 5, n));
      PlCheck(PL_put_int64(a + 6, k));
      PlCheck(PL_put_term(a + 7, rest));
      PlCheck(PL_cons_functor_v(result, unknown8, a));
      return PL_unify(PL_A10.C_, result);
    }
    if (in_parent) --k;
    PlCheck(PL_put_term(rest, next));
    if (known == GroupResults::proved) {
      covered.push_back(i);
      if (++n > max) break;  // rest: the examples after i
    }
  }
  put_ints(list, covered);
  PlCheck(PL_put_int64(count, n));
  PlCheck(PL_cons_functor(result, done3, list, count, rest));
  return PL_unify(PL_A10.C_, result);
}

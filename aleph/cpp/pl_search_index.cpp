// The foreign library of aleph/ (aleph4pl): the search index of one
// search (search_index.hpp) and the cover cache, as blobs, for
// aleph/aleph_native.pl. Registered in module aleph_native. Each blob is
// used by the thread whose search made it; *_free/1 releases its memory
// at once (the search's cleanup), atom garbage collection the blob itself.
//
// Hot paths use the plain C interface (no PlTerm per list cell): they run
// once or more per clause the search constructs. The group results are in
// pl_group_results.cpp.

#define PROLOG_MODULE "aleph_native"

#include "native_blob.hpp"
#include "search_index.hpp"

#include <SWI-Stream.h>
#include <SWI-cpp2.h>

#include <algorithm>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

using plocrl::SearchIndex;
using namespace aleph_native;

namespace {

int write_index(IOSTREAM* s, atom_t, int) { return Sfprintf(s, "<aleph_search_index>") >= 0; }
int write_cache(IOSTREAM* s, atom_t, int) { return Sfprintf(s, "<aleph_cover_cache>") >= 0; }

PL_blob_t index_blob = {PL_BLOB_MAGIC, PL_BLOB_NOCOPY, "aleph_search_index", release_holder<SearchIndex>,
                        nullptr, write_index, nullptr, nullptr, nullptr, 0, {}, 0, 0, nullptr, 0};

// The cover cache: clause keys (SearchIndex::clause_key) to slots, and
// each slot's entry as a record (none until cover_cache_put/3), with the
// entry's two counts, which a hit gives without copying the entry.
struct CoverCache {
  std::unordered_map<std::string, std::size_t> slots;
  std::vector<record_t> entries;
  std::vector<std::int64_t> negatives, randoms;  // per slot: NN and RN of e/5
  std::string key;  // scratch
  ~CoverCache() {
    for (record_t r : entries)
      if (r) PL_erase(r);
  }
};

PL_blob_t cache_blob = {PL_BLOB_MAGIC, PL_BLOB_NOCOPY, "aleph_cover_cache", release_holder<CoverCache>,
                        nullptr, write_cache, nullptr, nullptr, nullptr, 0, {}, 0, 0, nullptr, 0};

SearchIndex& index_of(term_t t) { return get_object<SearchIndex>(t, &index_blob, "aleph_search_index"); }
CoverCache& cache_of(term_t t) { return get_object<CoverCache>(t, &cache_blob, "aleph_cover_cache"); }

// l(Inputs, Outputs, Shape, Variables), or l(Inputs, Outputs, Shape,
// Variables, Lazy) with Lazy true for a literal with lazily evaluated
// constants.
SearchIndex::Literal get_literal(term_t t) {
  static const functor_t l4 = PL_new_functor(PL_new_atom("l"), 4);
  static const functor_t l5 = PL_new_functor(PL_new_atom("l"), 5);
  const bool five = PL_is_functor(t, l5);
  if (!five && !PL_is_functor(t, l4)) throw PlTypeError("l(Inputs, Outputs, Shape, Variables[, Lazy])", PlTerm_term_t(t));
  term_t a = PL_new_term_ref();
  SearchIndex::Literal lit;
  PlCheck(PL_get_arg(1, t, a));
  get_ints(a, lit.inputs);
  PlCheck(PL_get_arg(2, t, a));
  get_ints(a, lit.outputs);
  PlCheck(PL_get_arg(3, t, a));
  lit.shape = get_int(a);
  PlCheck(PL_get_arg(4, t, a));
  get_ints(a, lit.variables);
  if (five) {
    int lazy = 0;
    PlCheck(PL_get_arg(5, t, a));
    if (!PL_get_bool(a, &lazy)) throw PlTypeError("bool", PlTerm_term_t(a));
    lit.lazy = lazy;
  }
  return lit;
}

thread_local std::vector<int> lits_scratch;

}  // namespace

// search_index_new(+Head, +Literals, -Index): Head and each of Literals
// (literal 1 first) are l(Inputs, Outputs, Shape, Variables).
PREDICATE(search_index_new, 3) {
  SearchIndex::Literal head = get_literal(PL_A1.C_);
  std::vector<SearchIndex::Literal> literals;
  term_t item = PL_new_term_ref(), tail = PL_copy_term_ref(PL_A2.C_);
  while (PL_get_list(tail, item, tail)) literals.push_back(get_literal(item));
  if (!PL_get_nil(tail)) throw PlTypeError("list", PL_A2);
  std::unique_ptr<SearchIndex> index;
  try {
    index = std::make_unique<SearchIndex>(head, std::move(literals));
  } catch (const std::invalid_argument& e) {
    throw PlDomainError(e.what(), PL_A1);
  }
  return put_holder(PL_A3, &index_blob, std::move(index));
}

// search_index_free(+Index): its memory released; later use raises an
// existence error. Freeing twice is allowed.
PREDICATE(search_index_free, 1) {
  get_holder<SearchIndex>(PL_A1.C_, &index_blob, "aleph_search_index").reset();
  return true;
}

namespace {

// The cover cache's answer for the clause whose key is cache.key: hit
// (its entry), or the slot to fill (made now when the key is new).
std::size_t key_slot(CoverCache& cache) {
  auto found = cache.slots.find(cache.key);
  if (found != cache.slots.end()) return found->second;
  const std::size_t slot = cache.entries.size();
  cache.slots.emplace(cache.key, slot);
  cache.entries.push_back(nullptr);
  cache.negatives.push_back(0);
  cache.randoms.push_back(0);
  return slot;
}

// t = hit(Slot, NN, RN) when the slot has an entry (cover_cache_entry/3
// gives the entry), else Miss(Slot).
void put_found(term_t t, const CoverCache& cache, std::size_t slot, functor_t miss) {
  static const functor_t hit3 = PL_new_functor(PL_new_atom("hit"), 3);
  term_t a = PL_new_term_refs(3);
  PlCheck(PL_put_int64(a, std::int64_t(slot)));
  if (cache.entries[slot]) {
    PlCheck(PL_put_int64(a + 1, cache.negatives[slot]));
    PlCheck(PL_put_int64(a + 2, cache.randoms[slot]));
    PlCheck(PL_cons_functor_v(t, hit3, a));
  } else {
    PlCheck(PL_cons_functor(t, miss, a));
  }
}

functor_t miss_functor() {
  static const functor_t f = PL_new_functor(PL_new_atom("miss"), 1);
  return f;
}

}  // namespace

namespace {

// What search_index_children/6 needs to make a fast hit's node itself:
// fast(NMax, EvalFn, Split, PN, L1, PC, NB, Cache) (aleph_search's
// hit_node/5).
struct FastHits {
  bool on = false;
  std::int64_t nmax = 0, pn = 0, l1 = 0;
  bool compression = false;  // else coverage
  bool split = false;
  term_t pc = 0, nb = 0, cache = 0;
};

FastHits get_fast(term_t t) {
  FastHits f;
  static const functor_t fast8 = PL_new_functor(PL_new_atom("fast"), 8);
  static const atom_t none = PL_new_atom("none"), coverage = PL_new_atom("coverage"),
                      compression = PL_new_atom("compression");
  atom_t name;
  if (PL_get_atom(t, &name) && name == none) return f;
  if (!PL_is_functor(t, fast8)) throw PlTypeError("fast(NMax, EvalFn, Split, PN, L1, PC, NB, Cache) or none", PlTerm_term_t(t));
  term_t a = PL_new_term_ref();
  auto int_arg = [&](int i) {
    std::int64_t v;
    PlCheck(PL_get_arg(i, t, a));
    if (!PL_get_int64(a, &v)) throw PlTypeError("integer", PlTerm_term_t(a));
    return v;
  };
  f.nmax = int_arg(1);
  PlCheck(PL_get_arg(2, t, a));
  atom_t fn;
  if (!PL_get_atom(a, &fn)) throw PlTypeError("atom", PlTerm_term_t(a));
  if (fn == compression) f.compression = true;
  else if (fn != coverage) throw PlDomainError("coverage_or_compression", PlTerm_term_t(a));
  int split = 0;
  PlCheck(PL_get_arg(3, t, a));
  if (!PL_get_bool(a, &split)) throw PlTypeError("bool", PlTerm_term_t(a));
  f.split = split;
  f.pn = int_arg(4);
  f.l1 = int_arg(5);
  f.pc = PL_new_term_refs(3);
  f.nb = f.pc + 1;
  f.cache = f.pc + 2;
  PlCheck(PL_get_arg(6, t, f.pc));
  PlCheck(PL_get_arg(7, t, f.nb));
  PlCheck(PL_get_arg(8, t, f.cache));
  f.on = true;
  return f;
}

// node(Lits1, [], Mask1, l(PN, NN, L1, RN), Score, PC, entry(Cache, Slot,
// NB), ver(NK, false)) for a hit of slot with NN negatives and RN random
// examples: as hit_node/5 makes it (Score: coverage P - N, compression
// P - N - L + 1; NK: NN when proofs are split, else 0).
void put_hit_node(term_t t, const FastHits& f, int mask1, const std::vector<int>& lits1, std::size_t slot,
                  std::int64_t nn, std::int64_t rn) {
  static const functor_t node8 = PL_new_functor(PL_new_atom("node"), 8);
  static const functor_t l4 = PL_new_functor(PL_new_atom("l"), 4);
  static const functor_t entry3 = PL_new_functor(PL_new_atom("entry"), 3);
  static const functor_t ver2 = PL_new_functor(PL_new_atom("ver"), 2);
  static const atom_t false_atom = PL_new_atom("false");
  term_t a = PL_new_term_refs(8), b = PL_new_term_refs(4);
  put_ints(a, lits1);
  PlCheck(PL_put_nil(a + 1));
  PlCheck(PL_put_integer(a + 2, mask1));
  PlCheck(PL_put_int64(b, f.pn));
  PlCheck(PL_put_int64(b + 1, nn));
  PlCheck(PL_put_int64(b + 2, f.l1));
  PlCheck(PL_put_int64(b + 3, rn));
  PlCheck(PL_cons_functor_v(a + 3, l4, b));
  PlCheck(PL_put_int64(a + 4, f.compression ? f.pn - nn - f.l1 + 1 : f.pn - nn));
  PlCheck(PL_put_term(a + 5, f.pc));
  PlCheck(PL_put_int64(b, std::int64_t(slot)));
  PlCheck(PL_cons_functor(a + 6, entry3, f.cache, b, f.nb));
  PlCheck(PL_put_int64(b, f.split ? nn : 0));
  PlCheck(PL_put_atom(b + 1, false_atom));
  PlCheck(PL_cons_functor(a + 7, ver2, b, b + 1));
  PlCheck(PL_cons_functor_v(t, node8, a));
  PL_reset_term_refs(a);
}

}  // namespace

// search_index_children(+Index, +Cache, +Lits, +Mask, +Fast, -Children):
// the refinements of the clause Lits (whose variables Mask binds) by a
// literal it does not have, whose literal set the index has not seen
// (they are seen now), in ascending literal id: c(Id, Mask1, Lits1,
// Found), Lits1 the clause with Id inserted in proof order. Found is the
// cover cache's answer for Lits1 as cover_cache_find/4 gives it, or,
// for a clause after the first of these children with the same key and
// no entry yet, wait(Slot): the entry the earlier child's evaluation
// stores (cover_cache_slot/3); `none` when Cache is none.
//
// With Fast = fast(NMax, EvalFn, Split, PN, L1, PC, NB, CacheTerm), a hit
// with NN > max(NMax, 0) negatives by a literal without lazy constants
// is made into its node here (put_hit_node, as aleph_search's
// hit_node/5), and each run of such consecutive children is one item
// hits(K, Nodes, Tail): its K nodes, in order, as a list ending in the
// free variable Tail. Every node of a run is kept or dropped alike (same
// positives and length, some negatives), and none can be the best.
PREDICATE(search_index_children, 6) {
  SearchIndex& index = index_of(PL_A1.C_);
  CoverCache* cache = nullptr;
  if (!PL_A2.is_atom() || PL_A2.as_atom() != PlAtom("none")) cache = &cache_of(PL_A2.C_);
  std::vector<int>& lits = lits_scratch;
  get_ints(PL_A3.C_, lits);
  const int mask = get_int(PL_A4.C_);
  const FastHits fast = get_fast(PL_A5.C_);
  static const functor_t c4 = PL_new_functor(PL_new_atom("c"), 4);
  static const functor_t wait1 = PL_new_functor(PL_new_atom("wait"), 1);
  static const functor_t hits3 = PL_new_functor(PL_new_atom("hits"), 3);
  static const atom_t none = PL_new_atom("none");
  std::vector<SearchIndex::Refinement> fresh;
  try {
    for (const SearchIndex::Refinement& r : index.refinements(mask)) {
      bool in_clause = false;
      for (int l : lits) in_clause |= l == r.id;
      if (!in_clause && index.see(lits, r.id)) fresh.push_back(r);
    }
    for (int l : lits)
      if (l < 1 || l > index.literal_count()) throw std::out_of_range("not a literal id of the index");
  } catch (const std::out_of_range&) {
    throw PlDomainError("aleph_search_index_literal_or_mask", PL_A3);
  }
  // Slots in child order first (a later child waits for an earlier one's
  // slot), the list built from the last child back.
  std::vector<std::size_t> slots(fresh.size());
  std::vector<char> waits(fresh.size(), 0);
  std::vector<std::vector<int>> clauses(fresh.size());
  for (std::size_t k = 0; k < fresh.size(); ++k) {
    index.insert_literal(lits, fresh[k].id, mask, clauses[k]);
    if (!cache) continue;
    cache->key.clear();
    index.clause_key(clauses[k], cache->key);
    slots[k] = key_slot(*cache);
    for (std::size_t j = 0; j < k && !waits[k]; ++j) waits[k] = slots[j] == slots[k] && !cache->entries[slots[k]];
  }
  const std::int64_t nmin = std::max<std::int64_t>(fast.nmax, 0);
  std::vector<char> fast_hit(fresh.size(), 0);
  if (fast.on && cache)
    for (std::size_t k = 0; k < fresh.size(); ++k)
      fast_hit[k] = !waits[k] && cache->entries[slots[k]] && cache->negatives[slots[k]] > nmin &&
                    !index.literal(fresh[k].id).lazy;
  term_t list = PL_new_term_ref(), child = PL_new_term_ref(), id = PL_new_term_ref(), mask1 = PL_new_term_ref(),
         lits1 = PL_new_term_ref(), found = PL_new_term_ref(), run = PL_new_term_ref(), tail = PL_new_term_ref(),
         count = PL_new_term_ref();
  PlCheck(PL_put_nil(list));
  std::int64_t in_run = 0;  // nodes of the run being built (from its end)
  for (std::size_t k = fresh.size(); k-- > 0;) {
    if (fast_hit[k]) {
      if (in_run == 0) {
        PlCheck(PL_put_variable(tail));
        PlCheck(PL_put_term(run, tail));
      }
      put_hit_node(child, fast, fresh[k].mask, clauses[k], slots[k], cache->negatives[slots[k]],
                   cache->randoms[slots[k]]);
      PlCheck(PL_cons_list(run, child, run));
      ++in_run;
      if (k > 0 && fast_hit[k - 1]) continue;
      PlCheck(PL_put_int64(count, in_run));
      PlCheck(PL_cons_functor(child, hits3, count, run, tail));
      PlCheck(PL_cons_list(list, child, list));
      in_run = 0;
      continue;
    }
    PlCheck(PL_put_integer(id, fresh[k].id));
    PlCheck(PL_put_integer(mask1, fresh[k].mask));
    put_ints(lits1, clauses[k]);
    if (!cache)
      PlCheck(PL_put_atom(found, none));
    else
      put_found(found, *cache, slots[k], waits[k] ? wait1 : miss_functor());
    PlCheck(PL_cons_functor(child, c4, id, mask1, lits1, found));
    PlCheck(PL_cons_list(list, child, list));
  }
  return PL_unify(PL_A6.C_, list);
}

// search_index_forget_seen(+Index): no literal set is seen any more (a
// new beam of an iterative beam search).
PREDICATE(search_index_forget_seen, 1) {
  index_of(PL_A1.C_).forget_seen();
  return true;
}

// cover_cache_new(-Cache), cover_cache_free(+Cache) (as search_index_free/1).
PREDICATE(cover_cache_new, 1) { return put_holder(PL_A1, &cache_blob, std::make_unique<CoverCache>()); }

PREDICATE(cover_cache_free, 1) {
  get_holder<CoverCache>(PL_A1.C_, &cache_blob, "aleph_cover_cache").reset();
  return true;
}

// cover_cache_find(+Cache, +Index, +Lits, -Result): Result is hit(Slot,
// NN, RN) when the clause Lits of Index's search, up to the renaming of
// its variables, has an entry (NN and RN its counts, the entry itself
// from cover_cache_entry/3), else miss(Slot), the slot cover_cache_put/3
// fills. The shapes of every index used with one cache must come from
// one numbering.
PREDICATE(cover_cache_find, 4) {
  CoverCache& cache = cache_of(PL_A1.C_);
  SearchIndex& index = index_of(PL_A2.C_);
  std::vector<int>& lits = lits_scratch;
  get_ints(PL_A3.C_, lits);
  cache.key.clear();
  try {
    index.clause_key(lits, cache.key);
  } catch (const std::out_of_range&) {
    throw PlDomainError("aleph_search_index_literals", PL_A3);
  }
  term_t result = PL_new_term_ref();
  put_found(result, cache, key_slot(cache), miss_functor());
  return PL_unify(PL_A4.C_, result);
}

// cover_cache_slot(+Cache, +Slot, -Found): hit(Slot, NN, RN) when Slot
// has an entry, else miss(Slot).
PREDICATE(cover_cache_slot, 3) {
  CoverCache& cache = cache_of(PL_A1.C_);
  const int slot = get_int(PL_A2.C_);
  if (slot < 0 || std::size_t(slot) >= cache.entries.size()) throw PlDomainError("cover_cache_slot", PL_A2);
  term_t result = PL_new_term_ref();
  put_found(result, cache, std::size_t(slot), miss_functor());
  return PL_unify(PL_A3.C_, result);
}

// cover_cache_put(+Cache, +Slot, +Entry): Entry, e(NC, NN, Stopped, PB,
// RN) with NN and RN integers, kept for Slot's clause.
PREDICATE(cover_cache_put, 3) {
  CoverCache& cache = cache_of(PL_A1.C_);
  const int slot = get_int(PL_A2.C_);
  if (slot < 0 || std::size_t(slot) >= cache.entries.size()) throw PlDomainError("cover_cache_slot", PL_A2);
  static const functor_t e5 = PL_new_functor(PL_new_atom("e"), 5);
  term_t a = PL_new_term_ref();
  std::int64_t nn, rn;
  if (!PL_is_functor(PL_A3.C_, e5) || !PL_get_arg(2, PL_A3.C_, a) || !PL_get_int64(a, &nn) ||
      !PL_get_arg(5, PL_A3.C_, a) || !PL_get_int64(a, &rn))
    throw PlTypeError("aleph_cover_entry", PL_A3);
  record_t& r = cache.entries[std::size_t(slot)];
  if (r) PL_erase(r);
  r = PL_record(PL_A3.C_);
  cache.negatives[std::size_t(slot)] = nn;
  cache.randoms[std::size_t(slot)] = rn;
  return true;
}

// cover_cache_entry(+Cache, +Slot, -Entry): the entry kept for Slot.
PREDICATE(cover_cache_entry, 3) {
  CoverCache& cache = cache_of(PL_A1.C_);
  const int slot = get_int(PL_A2.C_);
  if (slot < 0 || std::size_t(slot) >= cache.entries.size() || !cache.entries[std::size_t(slot)])
    throw PlDomainError("cover_cache_slot_with_entry", PL_A2);
  term_t entry = PL_new_term_ref();
  PlCheck(PL_recorded(cache.entries[std::size_t(slot)], entry));
  return PL_unify(PL_A3.C_, entry);
}

// aleph_native_objects(-Indexes, -Caches): the search indexes and cover
// caches made and not yet freed.
PREDICATE(aleph_native_objects, 2) {
  return PL_A1.unify_integer(live_count<SearchIndex>().load()) && PL_A2.unify_integer(live_count<CoverCache>().load());
}

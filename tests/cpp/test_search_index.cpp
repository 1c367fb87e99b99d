// The ILP search index (search_index.hpp) on a hand-made bottom clause:
//   head h(A)                       A: mode variable 1, key variable 0
//   1 member(B, A)   in {1} out {2}    key variables 0 (A), 1 (B)
//   2 member(C, A)   in {1} out {3}    0, 2
//   3 angle(B, C)    in {2, 3}         1, 2
//   4 member(D, A)   in {1} out {4}    0, 3
//   5 big(B)         in {2}            1
//   6 big(C)         in {3}            2
//   7 flat           no variables
// Shapes: 0 the head, 1 member(_, _), 2 angle(_, _), 3 big(_), 4 flat.
#include "search_index.hpp"

#include <doctest/doctest.h>

#include <stdexcept>
#include <string>
#include <vector>

using plocrl::SearchIndex;

namespace {

SearchIndex make_index() {
  SearchIndex::Literal head{{1}, {}, 0, {0}};
  std::vector<SearchIndex::Literal> lits = {
      {{1}, {2}, 1, {1, 0}},  // member(B, A): B occurs first
      {{1}, {3}, 1, {2, 0}},  // member(C, A)
      {{2, 3}, {}, 2, {1, 2}},
      {{1}, {4}, 1, {3, 0}},
      {{2}, {}, 3, {1}},
      {{3}, {}, 3, {2}},
      {{}, {}, 4, {}},
  };
  return SearchIndex(head, lits);
}

std::vector<int> ids(const std::vector<SearchIndex::Refinement>& rs) {
  std::vector<int> out;
  for (const auto& r : rs) out.push_back(r.id);
  return out;
}

std::string key(const SearchIndex& index, const std::vector<int>& lits) {
  std::string k;
  index.clause_key(lits, k);
  return k;
}

}  // namespace

TEST_CASE("SearchIndex/RefinementsByMask") {
  SearchIndex index = make_index();
  // From the head: the literals with inputs {A} only, and the one without inputs.
  const auto& root = index.refinements(0);
  CHECK(ids(root) == std::vector<int>{1, 2, 4, 7});
  // After member(B, A): big(B) becomes possible, angle(B, C) not yet.
  const int after_b = root[0].mask;
  CHECK(ids(index.refinements(after_b)) == std::vector<int>{1, 2, 4, 5, 7});
  // After member(B, A) and member(C, A): angle and both bigs.
  int after_bc = -1;
  for (const auto& r : index.refinements(after_b))
    if (r.id == 2) after_bc = r.mask;
  REQUIRE(after_bc >= 0);
  CHECK(ids(index.refinements(after_bc)) == std::vector<int>{1, 2, 3, 4, 5, 6, 7});
  // The same variable set reached another way has the same mask id.
  int after_cb = -1;
  for (const auto& r : index.refinements(root[1].mask))
    if (r.id == 1) after_cb = r.mask;
  CHECK(after_cb == after_bc);
  CHECK_THROWS_AS(index.refinements(1000), std::out_of_range);
}

TEST_CASE("SearchIndex/InsertLiteralInProofOrder") {
  SearchIndex index = make_index();
  const int after_b = index.refinements(0)[0].mask;
  int bcd = -1;
  for (const auto& r : index.refinements(after_b))
    if (r.id == 2)
      for (const auto& s : index.refinements(r.mask))
        if (s.id == 4) bcd = s.mask;
  REQUIRE(bcd >= 0);
  std::vector<int> out;
  // angle(B, C) goes right after member(C, A), before member(D, A).
  index.insert_literal({1, 2, 4}, 3, bcd, out);
  CHECK(out == std::vector<int>{1, 2, 3, 4});
  // big(B) right after member(B, A), which binds B.
  index.insert_literal({1, 2, 3, 4}, 5, bcd, out);
  CHECK(out == std::vector<int>{1, 5, 2, 3, 4});
  // A literal with an output goes last.
  index.insert_literal({1, 2}, 4, bcd, out);
  CHECK(out == std::vector<int>{1, 2, 4});
  // A literal without variables is a test from the start: first.
  index.insert_literal({1, 2}, 7, bcd, out);
  CHECK(out == std::vector<int>{7, 1, 2});
  // big(B) after a leading test: after member(B, A), here last.
  index.insert_literal({7, 1}, 5, bcd, out);
  CHECK(out == std::vector<int>{7, 1, 5});
}

TEST_CASE("SearchIndex/SeenSetsIgnoreOrder") {
  SearchIndex index = make_index();
  CHECK(index.see({1, 2}, 3));
  CHECK_FALSE(index.see({2, 1}, 3));
  CHECK_FALSE(index.see({3, 2}, 1));
  CHECK(index.see({1, 2}, 4));
  index.forget_seen();
  CHECK(index.see({1, 2}, 3));
  // Past the first table size (1024 slots, half full at most): it grows.
  int fresh = 0, again = 0;
  for (int i = 1; i <= 5000; ++i) fresh += index.see({i}, i + 5000);
  for (int i = 1; i <= 5000; ++i) again += index.see({i + 5000}, i);
  CHECK(fresh == 5000);
  CHECK(again == 0);
  // Sets that do not pack (9 ids, an id past 16 bits) are kept apart.
  CHECK(index.see({1, 2, 3, 4, 5, 6, 7, 8}, 9));
  CHECK_FALSE(index.see({9, 8, 7, 6, 5, 4, 3, 2}, 1));
  CHECK(index.see({1, 2, 3, 4, 5, 6, 7}, 8));  // its first 8 ids: another set
  CHECK(index.see({1}, 70000));
  CHECK_FALSE(index.see({70000}, 1));
  CHECK(index.see({1}, 70000 - 65536));        // not the same 16 low bits' set
  index.forget_seen();
  CHECK(index.see({9, 8, 7, 6, 5, 4, 3, 2}, 1));
  CHECK(index.see({70000}, 1));
  CHECK(index.see({5001}, 1));
}

TEST_CASE("SearchIndex/ClauseKeysUpToRenaming") {
  SearchIndex index = make_index();
  // member(B, A), big(B) and member(C, A), big(C): the same clause renamed.
  CHECK(key(index, {1, 5}) == key(index, {2, 6}));
  // member(B, A), big(C) is not: C is not bound by the clause's member.
  CHECK(key(index, {1, 5}) != key(index, {2, 5}));
  // member(B, A), member(C, A) and member(C, A), member(B, A): a renaming.
  CHECK(key(index, {1, 2}) == key(index, {2, 1}));
  // ... and member(B, A), member(D, A) too.
  CHECK(key(index, {1, 4}) == key(index, {1, 2}));
  // angle(B, C) after the members in either order: not a renaming of each other.
  CHECK(key(index, {1, 2, 3}) != key(index, {2, 1, 3}));
  CHECK(key(index, {}) != key(index, {7}));
  CHECK(key(index, {7}) == key(index, {7}));
  CHECK_THROWS_AS(key(index, {8}), std::out_of_range);
}

TEST_CASE("SearchIndex/BadNumbers") {
  SearchIndex::Literal head{{1}, {}, 0, {0}};
  CHECK_THROWS_AS(SearchIndex(head, {{{0}, {}, 1, {0}}}), std::invalid_argument);
  CHECK_THROWS_AS(SearchIndex(head, {{{1}, {}, -1, {0}}}), std::invalid_argument);
  CHECK_THROWS_AS(SearchIndex(head, {{{1}, {}, 1, {-1}}}), std::invalid_argument);
}

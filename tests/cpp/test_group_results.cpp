// The group cache's results (group_results.hpp): what a record knows, and
// the group proofs' rule for a clause of several groups on one example.
#include "group_results.hpp"

#include <doctest/doctest.h>

#include <stdexcept>
#include <vector>

using plocrl::GroupResults;

TEST_CASE("GroupResults/records know what was set, apart") {
  GroupResults r;
  const int a = r.add(), b = r.add();
  CHECK(a == 0);
  CHECK(b == 1);
  CHECK(r.used() == 0);
  CHECK(r.known(a, 0) == GroupResults::unknown);
  r.set(a, 3, true);
  r.set(a, 200, false);  // past the first words
  CHECK(r.used() == 1);
  CHECK(r.known(a, 3) == GroupResults::proved);
  CHECK(r.known(a, 200) == GroupResults::disproved);
  CHECK(r.known(a, 4) == GroupResults::unknown);
  CHECK(r.known(b, 3) == GroupResults::unknown);
  r.set(a, 3, false);  // a result, once known, stays
  CHECK(r.known(a, 3) == GroupResults::proved);
  r.set(b, 64, true);
  CHECK(r.used() == 2);
  CHECK(r.ids(a, true) == std::vector<int>{3});
  CHECK(r.ids(a, false) == std::vector<int>{200});
  CHECK(r.ids(b, true) == std::vector<int>{64});
}

TEST_CASE("GroupResults/bad handles and ids throw") {
  GroupResults r;
  r.add();
  CHECK_THROWS_AS((void)r.known(1, 0), std::out_of_range);
  CHECK_THROWS_AS((void)r.known(-1, 0), std::out_of_range);
  CHECK_THROWS_AS((void)r.known(0, -1), std::out_of_range);
  CHECK_THROWS_AS(r.set(2, 0, true), std::out_of_range);
  CHECK(r.used() == 0);
}

TEST_CASE("GroupResults/a clause covers an example when every group proves it, in order") {
  GroupResults r;
  const int g0 = r.add(), g1 = r.add(), g2 = r.add();
  const int hs[3] = {g0, g1, g2};
  int missing = -7;
  // Nothing known: the first group is needed first.
  CHECK(plocrl::clause_covers(r, hs, 3, 2, false, 5, &missing) == GroupResults::unknown);
  CHECK(missing == 0);
  r.set(g0, 5, true);
  CHECK(plocrl::clause_covers(r, hs, 3, 2, false, 5, &missing) == GroupResults::unknown);
  CHECK(missing == 1);
  // A group that does not prove it ends the test: the third is not needed.
  r.set(g1, 5, false);
  missing = -7;
  CHECK(plocrl::clause_covers(r, hs, 3, 2, false, 5, &missing) == GroupResults::disproved);
  CHECK(missing == -7);
  r.set(g1, 6, true);
  r.set(g0, 6, true);
  r.set(g2, 6, true);
  CHECK(plocrl::clause_covers(r, hs, 3, 2, false, 6, &missing) == GroupResults::proved);
  CHECK(plocrl::clause_covers(r, hs, 0, -1, false, 6, &missing) == GroupResults::proved);  // no group
}

TEST_CASE("GroupResults/an example the parent covers needs only the new group") {
  GroupResults r;
  const int g0 = r.add(), g1 = r.add();
  const int hs[2] = {g0, g1};
  int missing = -7;
  r.set(g0, 1, false);  // not looked at: the parent covers example 1
  CHECK(plocrl::clause_covers(r, hs, 2, 1, true, 1, &missing) == GroupResults::unknown);
  CHECK(missing == 1);
  r.set(g1, 1, true);
  CHECK(plocrl::clause_covers(r, hs, 2, 1, true, 1, &missing) == GroupResults::proved);
  r.set(g1, 2, false);
  CHECK(plocrl::clause_covers(r, hs, 2, 1, true, 2, &missing) == GroupResults::disproved);
  // No new group (the parent's own groups): covered.
  CHECK(plocrl::clause_covers(r, hs, 2, -1, true, 9, &missing) == GroupResults::proved);
}

TEST_CASE("GroupResults/a unary join is decided from its tables, in test order") {
  GroupResults r;
  const int g = r.add(), plain = r.add();
  r.set_unary(g, {7, 8, 9});
  // No table yet: not decided.
  CHECK(r.decide(g, 4) == GroupResults::unknown);
  r.set_table(7, 4, {0b0110});
  CHECK(r.decide(g, 4) == GroupResults::unknown);  // test 8's table is needed
  // Test 8 leaves no position: disproved without test 9's table.
  r.set_table(8, 4, {0b1001});
  CHECK(r.decide(g, 4) == GroupResults::disproved);
  CHECK(r.known(g, 4) == GroupResults::disproved);
  CHECK(r.decided() == 1);
  // A position in every table, past the first word: proved.
  r.set_table(7, 5, {0, 1u << 3});
  r.set_table(8, 5, {1, (1u << 3) | 1u});
  r.set_table(9, 5, {0, 1u << 3});
  CHECK(r.decide(g, 5) == GroupResults::proved);
  CHECK(r.ids(g, true) == std::vector<int>{5});
  // A shorter table ends the AND: the words past it are 0.
  r.set_table(7, 6, {0, 1});
  r.set_table(8, 6, {1});
  CHECK(r.decide(g, 6) == GroupResults::disproved);
  // A table, once set, stays; a record without unary tests is not decided.
  r.set_table(7, 6, {1});
  r.set_table(7, 7, {1});
  r.set_table(8, 7, {1});
  r.set_table(9, 7, {1});
  CHECK(r.decide(plain, 7) == GroupResults::unknown);
  CHECK(r.decided() == 3);
  // The walk's rule decides the group where it needs it.
  const int hs[2] = {plain, g};
  int missing = -7;
  r.set(plain, 7, true);
  CHECK(plocrl::clause_covers(r, hs, 2, 1, false, 7, &missing) == GroupResults::proved);
  CHECK(r.known(g, 7) == GroupResults::proved);
  CHECK_THROWS_AS(r.set_unary(g, {}), std::invalid_argument);
  CHECK_THROWS_AS(r.set_unary(5, {1}), std::out_of_range);
  CHECK_THROWS_AS(r.set_table(-1, 0, {1}), std::out_of_range);
}

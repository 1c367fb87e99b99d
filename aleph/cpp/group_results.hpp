#pragma once
// What each goal group of the ILP engine's group cache (aleph/
// aleph_group_cache.pl) is known to prove: per group record, two bitsets
// over example ids (proved, not proved), and the walk over a clause's
// examples that the group proofs (aleph/aleph_group_proofs.pl) make with
// them. Pure C++, no Prolog: the Prolog layer is pl_group_results.cpp.
//
// Ours, not a library's: the walk runs for every clause the search proves,
// over every example its parent covered, testing a bit of each group per
// example (10^7 tests in a learning run); in Prolog, with the bitsets as
// big integers, it was about a tenth of a warm search's time.

#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace plocrl {

class GroupResults {
 public:
  enum Known : int { unknown = -1, disproved = 0, proved = 1 };

  // A new record, with nothing known; its handle (0 up).
  int add();
  int size() const { return int(records_.size()); }
  // Records with at least one result (the group cache's size bound).
  int used() const { return used_; }

  // What record h knows of example xid. Throws std::out_of_range for an
  // unknown handle or a negative xid.
  Known known(int h, int xid) const;
  // Records that h proves (or does not prove) example xid; once set, a
  // result is not changed (the proofs are deterministic).
  void set(int h, int xid, bool proves);
  // The xids h is known to prove, or not to prove, ascending.
  std::vector<int> ids(int h, bool proves) const;

  // The element join's unary tables (aleph/aleph_join.pl), mirrored: the
  // bitset over a list's positions where test `test` holds on example
  // xid (bit i of word i / 64). A table, once set, is not changed.
  void set_table(int test, int xid, std::vector<std::uint64_t> bits);
  // Record h's group is a unary join: one list variable, these tests
  // (ids as in set_table), ANDed in this order. Throws std::out_of_range
  // for an unknown handle, std::invalid_argument for no tests.
  void set_unary(int h, std::vector<int> tests);
  // known(h, xid), else, when h is a unary join whose tables on xid are
  // set up to its decision, that decision, set as set() does: proved when
  // the AND of all its tables has a bit, disproved at the first table
  // that leaves none (the tables after it are not needed, as in the join).
  // Saves the walk a return to Prolog for each group decided by tables
  // made for other groups (most of a learning run's group proofs).
  Known decide(int h, int xid);
  // The results decide() has set.
  std::int64_t decided() const { return decided_; }

 private:
  struct Record {
    std::vector<std::uint64_t> proved, disproved;
    std::vector<int> unary;  // the unary join's tests; empty: not one
  };
  struct Table {
    std::uint32_t offset, words;  // in pool_
  };
  const Record& record(int h) const;
  static std::uint64_t table_key(int test, int xid) {
    return std::uint64_t(std::uint32_t(test)) << 32 | std::uint32_t(xid);
  }
  std::vector<Record> records_;
  int used_ = 0;
  std::unordered_map<std::uint64_t, Table> tables_;
  std::vector<std::uint64_t> pool_, and_;
  std::int64_t decided_ = 0;
};

// Whether the clause whose groups have the records handles[0..n) covers
// example xid, by the group proofs' rules: when the parent clause covers it
// (in_parent), only the new group handles[new_group] must prove it (it is
// covered when new_group < 0); else every group must, tested in handle
// order, the first that does not ending the test. A group's result is
// known or decided (GroupResults::decide). unknown: *missing is the index
// of the first group whose result is needed and neither.
GroupResults::Known clause_covers(GroupResults& results, const int* handles, int n, int new_group,
                                  bool in_parent, int xid, int* missing);

}  // namespace plocrl

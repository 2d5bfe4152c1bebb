// The dump reader: multi-timestep files, columns in any order, error messages with file:line.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "dump_reader.h"

using namespace cohesive_disk;

namespace {
std::string write_file(const std::string &name, const std::string &text)
{
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}
std::string frame(int step, const std::string &item, const std::string &columns,
                  const std::string &rows, int count)
{
  const std::string counter = item == "ATOMS" ? "NUMBER OF ATOMS" : "NUMBER OF ENTRIES";
  return "ITEM: TIMESTEP\n" + std::to_string(step) + "\nITEM: " + counter + "\n" +
         std::to_string(count) +
         "\nITEM: BOX BOUNDS pp pp ff\n0 10\n-1 9\n-0.5 0.5\nITEM: " + item + " " + columns + "\n" +
         rows;
}
}    // namespace

TEST(DumpReader, ReadsSeveralTimestepsWithColumnsInAnyOrder)
{
  const std::string atoms = write_file(
      "a.atoms", frame(5, "ATOMS", "x radius id y vx", "1 0.5 10 2 0\n2.1 0.5 20 2 0\n", 2) +
                     frame(6, "ATOMS", "id x y radius", "10 1 2 0.5\n20 1.9 2 0.5\n", 2));
  const std::string pairs =
      write_file("a.contacts", frame(6, "ENTRIES", "contact h Gr T Nv Ne N id2 id1",
                                     "1 -0.1 0 0.2 0 1 0.5 10 20\n", 1) +
                                   frame(5, "ENTRIES", "id1 id2 N Ne Nv T Gr h contact", "", 0));
  const std::vector<State> states = read_states(atoms, pairs);
  ASSERT_EQ(states.size(), 2u);
  EXPECT_EQ(states[0].timestep, 5);
  EXPECT_DOUBLE_EQ(states[0].disks[1].r.x, 2.1);
  EXPECT_TRUE(states[0].pairs.empty());
  const State &s = states[1];
  EXPECT_EQ(s.box.ylo, -1);
  EXPECT_TRUE(s.box.periodic_x && s.box.periodic_y);
  ASSERT_EQ(s.pairs.size(), 1u);
  EXPECT_EQ(s.pairs[0].i, 1);    // id1 = 20 is the second disk
  EXPECT_EQ(s.pairs[0].j, 0);
  EXPECT_DOUBLE_EQ(s.pairs[0].T, 0.2);
  EXPECT_FALSE(s.has_mass);
  EXPECT_EQ(read_states(atoms, pairs, 5).size(), 1u);
}

TEST(DumpReader, ErrorsNameFileLineAndProblem)
{
  const std::string atoms =
      write_file("b.atoms", frame(1, "ATOMS", "id x y radius", "1 1 2 0.5\n1 2 2 0.5\n", 2));
  const std::string pairs =
      write_file("b.contacts", frame(1, "ENTRIES", "id1 id2 N Ne Nv T Gr h contact", "", 0));
  try {
    read_states(atoms, pairs);
    FAIL() << "duplicate id accepted";
  } catch (const InputError &e) {
    EXPECT_EQ(std::string(e.what()), atoms + ":11: atom id 1 appears twice");
  }
}

TEST(DumpReader, PairListedTwiceIsAnError)
{
  const std::string atoms =
      write_file("c.atoms", frame(1, "ATOMS", "id x y radius", "1 1 2 0.5\n2 2 2 0.5\n", 2));
  const std::string pairs =
      write_file("c.contacts", frame(1, "ENTRIES", "id1 id2 N Ne Nv T Gr h contact",
                                     "1 2 0 0 0 0 0 0 1\n2 1 0 0 0 0 0 0 1\n", 2));
  EXPECT_THROW(read_states(atoms, pairs), InputError);
}

TEST(DumpReader, PositionsThatDoNotGiveTheDumpedGapsAreRejected)
{
  // the positions of ids 1 and 3 swapped: the gap of pair (1, 2) becomes 1.2 - 1 = 0.2
  const std::string atoms = write_file(
      "d.atoms", frame(1, "ATOMS", "id x y radius", "1 4 2 0.5\n2 1.9 2 0.5\n3 1 2 0.5\n", 3));
  const std::string pairs =
      write_file("d.contacts", frame(1, "ENTRIES", "id1 id2 N Ne Nv T Gr h contact",
                                     "2 3 0 0 0 0 0 -0.1 1\n1 2 0 0 0 0 0 -0.1 1\n", 2));
  try {
    read_states(atoms, pairs);
    FAIL() << "inconsistent gaps accepted";
  } catch (const InputError &e) {
    const std::string expected = pairs + ":11: pair (1, 2): h = -0.1 but |r_ij| - R_i - R_j = 1.1";
    EXPECT_EQ(std::string(e.what()).substr(0, expected.size()), expected);
    EXPECT_NE(std::string(e.what()).find("from the positions in " + atoms), std::string::npos);
  }
  // across the periodic boundary (L = 10): 1 at x = 0.45, 2 at 9.5, h = -0.05 (minimum image)
  const std::string wrapped =
      write_file("e.atoms", frame(1, "ATOMS", "id x y radius", "1 0.45 2 0.5\n2 9.5 2 0.5\n", 2));
  const std::string wrapped_pairs =
      write_file("e.contacts", frame(1, "ENTRIES", "id1 id2 N Ne Nv T Gr h contact",
                                     "1 2 0 0 0 0 0 -0.05 1\n", 1));
  EXPECT_EQ(read_states(wrapped, wrapped_pairs).front().pairs.size(), 1u);
}

TEST(DumpReader, ContactsBoxMustBeTheAtomsBox)
{
  const std::string atoms =
      write_file("f.atoms", frame(1, "ATOMS", "id x y radius", "1 1 2 0.5\n2 1.9 2 0.5\n", 2));
  std::string text =
      frame(1, "ENTRIES", "id1 id2 N Ne Nv T Gr h contact", "1 2 0 0 0 0 0 -0.1 1\n", 1);
  text.replace(text.find("0 10\n"), 5, "0 20\n");
  const std::string pairs = write_file("f.contacts", text);
  try {
    read_states(atoms, pairs);
    FAIL() << "different boxes accepted";
  } catch (const InputError &e) {
    EXPECT_EQ(std::string(e.what()), pairs + ":5: box [0, 20] x [-1, 9] differs from the box " +
                                         "[0, 10] x [-1, 9] of " + atoms +
                                         " at timestep 1 (the files do not describe the same "
                                         "state)");
  }
}

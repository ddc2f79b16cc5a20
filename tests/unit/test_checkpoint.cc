#include <dlmfd/simulation/checkpoint.h>

#include <gtest/gtest.h>

using namespace dlmfd;

namespace
{
  const std::vector<std::string> saved = {"geometry/cells per unit length = 32", "physics/Reynolds number = 40",
                                          "time/end time = 10", "output/output directory = out"};
}

TEST(ChangedStateEntry, StopAndOutputEntriesMayChange)
{
  EXPECT_EQ(changed_state_entry(saved, saved), "");
  EXPECT_EQ(changed_state_entry(saved, {"geometry/cells per unit length = 32", "physics/Reynolds number = 40",
                                        "time/end time = 20", "output/output directory = elsewhere"}),
            "");
}

TEST(ChangedStateEntry, AStateEntryIsNamedWithBothValues)
{
  EXPECT_EQ(changed_state_entry(saved, {"geometry/cells per unit length = 16", "physics/Reynolds number = 40",
                                        "time/end time = 10", "output/output directory = out"}),
            "geometry/cells per unit length = 32 at the checkpoint, 16 now");
  // an entry the run no longer has
  EXPECT_EQ(changed_state_entry(saved, {"physics/Reynolds number = 40"}),
            "geometry/cells per unit length (in the checkpoint, not known to this run)");
}

TEST(ChangedStateEntry, ANewEntryPassesAtItsDefaultOnly)
{
  auto now = saved;
  now.push_back("particles/new entry = 1");
  EXPECT_EQ(changed_state_entry(saved, now, {"particles/new entry = 1"}), "");
  EXPECT_EQ(changed_state_entry(saved, now, {"particles/new entry = 0"}),
            "particles/new entry = 1 (not in the checkpoint, and not its default)");
  EXPECT_EQ(changed_state_entry(saved, now), "particles/new entry = 1 (not in the checkpoint, and not its default)");
}

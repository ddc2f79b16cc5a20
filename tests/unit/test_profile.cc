#include <dlmfd/core/profile.h>

#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <thread>
#include <vector>

using namespace dlmfd;

TEST(Profile, ScopesAddCallsAndWallTimeToTheirRegion)
{
  Profile::process().clear();
  for (int k = 0; k < 3; ++k)
    {
      const ProfileScope outer("outer");
      const ProfileScope inner("inner");
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  const auto &data = Profile::process().data();
  ASSERT_EQ(data.size(), 2u);
  EXPECT_EQ(data.at("outer").calls, 3u);
  EXPECT_EQ(data.at("inner").calls, 3u);
  // three sleeps of 5 ms; the inner region's time is part of the outer's
  EXPECT_GE(data.at("inner").seconds, 0.015);
  EXPECT_GE(data.at("outer").seconds, data.at("inner").seconds);
  EXPECT_LT(data.at("outer").seconds, 1.);
}

TEST(Profile, WritesOneRowPerRegionWithTheSecondsOfEachRank)
{
  Profile::process().clear();
  Profile::process().add("b: second", 0.25);
  Profile::process().add("a: first", 1.5);
  Profile::process().add("a: first", 0.5);
  Profile::process().write("profile.csv", MPI_COMM_WORLD);
  std::ifstream            in("profile.csv");
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);)
    lines.push_back(l);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0], "region,calls,seconds_rank0");
  EXPECT_EQ(lines[1], "\"a: first\",2,2");
  EXPECT_EQ(lines[2], "\"b: second\",1,0.25");
  Profile::process().clear();
}

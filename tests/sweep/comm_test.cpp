// The processes of a sweep outside mpirun: one rank, and every collective the identity. (Two
// ranks under mpirun are tested through the binary in tests/cli/sweep_command_test.cpp.)

#include "sweep/comm.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

namespace boidloop::sweep {
namespace {

TEST(Comm, OneProcessOutsideMpirun) {
  ASSERT_EQ(std::getenv("OMPI_COMM_WORLD_SIZE"), nullptr) << "run this test without mpirun";
  const Comm& c = Comm::world();
  EXPECT_EQ(c.rank(), 0);
  EXPECT_EQ(c.size(), 1);
  EXPECT_EQ(c.local_size(), 1);
  std::string text = "plan";
  c.broadcast(text);
  EXPECT_EQ(text, "plan");
  EXPECT_EQ(c.sum(41), 41);
  c.barrier();
  EXPECT_FALSE(c.poll().has_value());
  c.abort("with one rank there is no one to stop");  // returns: the caller's error is enough
  EXPECT_EQ(&Comm::world(), &c);                     // one world
}

TEST(Comm, RankFromTheLaunchersEnvironment) {
  EXPECT_EQ(world_rank_from_environment(), 0);
  ::setenv("OMPI_COMM_WORLD_RANK", "3", 1);
  EXPECT_EQ(world_rank_from_environment(), 3);
  ::unsetenv("OMPI_COMM_WORLD_RANK");
  ::setenv("PMI_RANK", "2", 1);
  EXPECT_EQ(world_rank_from_environment(), 2);
  ::unsetenv("PMI_RANK");
  EXPECT_EQ(world_rank_from_environment(), 0);
}

}  // namespace
}  // namespace boidloop::sweep

// Who may command a robot: the participant whose Ready announced it.
#include <gtest/gtest.h>

#include "command_binding.h"

namespace shoal {
namespace {

CommandBinding::Participant participant(std::uint8_t n) {
  CommandBinding::Participant p;
  p.value[11] = n;
  return p;
}

TEST(CommandBinding, OnlyTheAnnouncingParticipantCommandsItsRobot) {
  CommandBinding b;
  EXPECT_TRUE(b.bind(3, participant(1)));
  EXPECT_TRUE(b.bind(5, participant(2)));
  EXPECT_TRUE(b.allows(3, participant(1)));
  EXPECT_TRUE(b.allows(5, participant(2)));
  // Robot 3's agent writing a command keyed robot 5.
  EXPECT_FALSE(b.allows(5, participant(1)));
  EXPECT_FALSE(b.allows(3, participant(9)));
}

TEST(CommandBinding, ARobotNobodyAnnouncedIsNobodysToCommand) {
  CommandBinding b;
  EXPECT_FALSE(b.allows(7, participant(1)));
}

TEST(CommandBinding, TheFirstReadyWinsAndTheSameOneMayRepeat) {
  CommandBinding b;
  EXPECT_TRUE(b.bind(4, participant(1)));
  EXPECT_TRUE(b.bind(4, participant(1)));
  EXPECT_FALSE(b.bind(4, participant(2)));
  EXPECT_TRUE(b.allows(4, participant(1)));
  EXPECT_FALSE(b.allows(4, participant(2)));
}

TEST(CommandBinding, OneParticipantMayHostSeveralRobots) {
  CommandBinding b;
  for (RobotId id : {1u, 2u, 3u}) EXPECT_TRUE(b.bind(id, participant(1)));
  for (RobotId id : {1u, 2u, 3u}) EXPECT_TRUE(b.allows(id, participant(1)));
}

}  // namespace
}  // namespace shoal

// Unit tests of the input words shared by the styles (sph_input.h).

#include "sph_input.h"

#include <gtest/gtest.h>

using namespace LAMMPS_NS::SPHSoil;

TEST(LogicalWord, TheWordsOfUtilsLogicalInAnyCase)
{
  for (const char *word : {"yes", "on", "true", "1", "YES", "True"}) EXPECT_EQ(logical_word(word), 1);
  for (const char *word : {"no", "off", "false", "0", "No", "OFF"}) EXPECT_EQ(logical_word(word), 0);
  for (const char *word : {"through", "open", "maybe", "2", ""}) EXPECT_EQ(logical_word(word), -1);
}

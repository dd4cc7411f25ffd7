// The DDS profile a process uses: GPIPM_DDS_CONFIG, else the installed file of GPIPM_DDS_PROFILE.
#include <gtest/gtest.h>

#include <cstdlib>
#include <stdexcept>
#include <string>

#include <gpipm/context.hpp>

namespace {

TEST(DdsProfile, NamesMapToTheirFiles) {
  EXPECT_EQ(gpipm::dds_profile_file(""), "cyclonedds.xml");
  EXPECT_EQ(gpipm::dds_profile_file("loopback"), "cyclonedds.xml");
  EXPECT_EQ(gpipm::dds_profile_file("network"), "cyclonedds_network.xml");
}

TEST(DdsProfile, AnUnknownProfileIsAnErrorListingTheKnownOnes) {
  try {
    gpipm::dds_profile_file("netwrok");
    FAIL();
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("GPIPM_DDS_PROFILE='netwrok' is not a DDS profile"), std::string::npos) << m;
    EXPECT_NE(m.find("loopback"), std::string::npos) << m;
    EXPECT_NE(m.find("network"), std::string::npos) << m;
  }
}

TEST(DdsProfile, AnExplicitConfigurationFileWinsOverTheProfile) {
  ::setenv("GPIPM_DDS_CONFIG", "/some/where/dds.xml", 1);
  ::setenv("GPIPM_DDS_PROFILE", "network", 1);
  EXPECT_EQ(gpipm::default_dds_config_path(), "/some/where/dds.xml");
  ::unsetenv("GPIPM_DDS_CONFIG");
  ::setenv("GPIPM_DDS_PROFILE", "bogus", 1);
  EXPECT_THROW(gpipm::default_dds_config_path(), std::invalid_argument);
  ::unsetenv("GPIPM_DDS_PROFILE");
}

}  // namespace

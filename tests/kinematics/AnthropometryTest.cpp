#include <gtest/gtest.h>

#include <QTemporaryDir>

#include "TestPaths.h"
#include "turmell/kinematics/Anthropometry.h"

namespace turmell::kinematics {
namespace {

QString errorOf(const std::variant<Anthropometry, QString>& r) {
  const auto* s = std::get_if<QString>(&r);
  return s ? *s : QString();
}

TEST(Anthropometry, DefaultsAreThePapers) {
  const Anthropometry a;
  EXPECT_EQ(a.height_mm, 1750.0);
  EXPECT_EQ(a.Q_mm, 5.0);
  EXPECT_EQ(a.R, 0.54);
  EXPECT_EQ(a.K_mm, 12.0);
  EXPECT_EQ(a.L_mm, 11.0);
  EXPECT_EQ(a.O_mm, 16.0);
  EXPECT_EQ(a.P_mm, 1.0);
  EXPECT_TRUE(a.validate().isEmpty());
}

TEST(Anthropometry, MissingKeysKeepDefaults) {
  const auto r = parseAnthropometry(R"({"height_mm": 1600, "st_about_z_deg": 20})");
  ASSERT_TRUE(std::holds_alternative<Anthropometry>(r)) << errorOf(r).toStdString();
  const Anthropometry& a = std::get<Anthropometry>(r);
  EXPECT_EQ(a.height_mm, 1600.0);
  EXPECT_EQ(a.st_about_z_deg, 20.0);
  EXPECT_EQ(a.Q_mm, 5.0);
}

TEST(Anthropometry, UnknownKeyIsNamed) {
  const QString e = errorOf(parseAnthropometry(R"({"height": 1600})"));
  EXPECT_TRUE(e.contains(QStringLiteral("unknown key \"height\""))) << e.toStdString();
}

TEST(Anthropometry, NonNumericValueIsNamed) {
  const QString e = errorOf(parseAnthropometry(R"({"Q_mm": "five"})"));
  EXPECT_TRUE(e.contains(QStringLiteral("Q_mm"))) << e.toStdString();
}

TEST(Anthropometry, MalformedJsonIsReported) {
  EXPECT_TRUE(errorOf(parseAnthropometry("{\"Q_mm\": 5,")).startsWith(QStringLiteral("malformed")));
  EXPECT_FALSE(errorOf(parseAnthropometry("[1, 2]")).isEmpty());
}

TEST(Anthropometry, ImplausibleValuesAreRefused) {
  EXPECT_TRUE(errorOf(parseAnthropometry(R"({"height_mm": 1.75})")).contains("height_mm"));
  EXPECT_TRUE(errorOf(parseAnthropometry(R"({"R": 1.5})")).contains("R"));
  EXPECT_TRUE(errorOf(parseAnthropometry(R"({"Q_mm": 0})")).contains("Q_mm"));
  EXPECT_TRUE(errorOf(parseAnthropometry(R"({"tc_about_x_deg": 400})")).contains("tc_about_x_deg"));
}

TEST(Anthropometry, MissingFileIsNamed) {
  const QString e = errorOf(loadAnthropometry(QStringLiteral("/nonexistent/anthro.json")));
  EXPECT_TRUE(e.contains(QStringLiteral("/nonexistent/anthro.json"))) << e.toStdString();
}

TEST(Anthropometry, LoadsTheSampleFile) {
  const auto r = loadAnthropometry(test::dataPath(QStringLiteral("anthropometry/tall.json")));
  ASSERT_TRUE(std::holds_alternative<Anthropometry>(r)) << errorOf(r).toStdString();
  EXPECT_EQ(std::get<Anthropometry>(r).height_mm, 1900.0);
}

}  // namespace
}  // namespace turmell::kinematics

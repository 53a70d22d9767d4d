// The one main() of every test executable: a single Q(Core)Application for the whole run, then
// GoogleTest.
#include <gtest/gtest.h>

#ifdef TURMELL_TEST_GUI
#include <QApplication>
using TestApplication = QApplication;
#else
#include <QCoreApplication>
using TestApplication = QCoreApplication;
#endif

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  TestApplication app(argc, argv);
  TestApplication::setOrganizationName(QStringLiteral("TurmellTests"));
  TestApplication::setApplicationName(QStringLiteral("turmell-tests"));
  return RUN_ALL_TESTS();
}

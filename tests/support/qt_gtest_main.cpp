// main() for GoogleTest suites that need a Qt event loop: a QCoreApplication (or a QApplication
// when REHAB_TEST_GUI is defined) exists for the whole run, so tests can wait on signals with a
// timeout.
#ifdef REHAB_TEST_GUI
#include <QApplication>
using TestApplication = QApplication;
#else
#include <QCoreApplication>
using TestApplication = QCoreApplication;
#endif

#include <gtest/gtest.h>

int main(int argc, char* argv[]) {
    ::testing::InitGoogleTest(&argc, argv);
    TestApplication app(argc, argv);
    TestApplication::setOrganizationName(QStringLiteral("RehabMotionTests"));
    TestApplication::setApplicationName(QStringLiteral("RehabMotionTests"));
    return RUN_ALL_TESTS();
}

// main() of the report tests: a QGuiApplication (fonts, QPdfWriter) on the offscreen platform,
// set here rather than by ctest so that test discovery needs no display either.
#include <QGuiApplication>
#include <gtest/gtest.h>

int main(int argc, char* argv[]) {
    ::testing::InitGoogleTest(&argc, argv);
    qputenv("QT_QPA_PLATFORM", "offscreen");
    QGuiApplication app(argc, argv);
    QGuiApplication::setOrganizationName(QStringLiteral("RehabMotionTests"));
    QGuiApplication::setApplicationName(QStringLiteral("RehabMotionTests"));
    return RUN_ALL_TESTS();
}

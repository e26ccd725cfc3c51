// Screenshot tests of the 3D skeleton view: the view renders under Xvfb with Qt 3D's OpenGL
// renderer, QRenderCapture reads the frame back, and the tests look for the bone colour in it.
// Every image is saved to the temporary directory (the path is printed) for a human to look at.
#include "rehab/motion/body_model.h"
#include "rehab/motion/pose.h"
#include "rehab/ui/skeleton_view.h"

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QGuiApplication>
#include <QImage>
#include <QSignalSpy>
#include <QTest>
#include <QToolButton>
#include <QWindow>
#include <Qt3DExtras/Qt3DWindow>
#include <Qt3DRender/QRenderCaptureReply>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <memory>
#include <numbers>
#include <vector>

namespace {

using rehab::motion::index;
using rehab::motion::Segment;
using rehab::ui::SkeletonView;

// Generous: a software-rendered frame takes ~30 ms, but the first one also compiles the shaders
// on a possibly busy machine.
constexpr int kCaptureTimeoutMs = 20000;
const Eigen::Vector3d kPelvisAtHipHeightM(0.0, 0.0, 0.93);

/// The pixels of an image that show a bone: the bone hue, strongly saturated, not in shadow.
struct BoneMask {
    int width = 0;
    int height = 0;
    std::vector<bool> isBone;
    int count = 0;
    double centroidX = 0.0;
    double centroidY = 0.0;
};

bool isBoneColoured(QRgb rgb) {
    // The bone colour's hue is 26 degrees. Shading only scales its channels (the bones have no
    // highlight), so lit or shaded bone stays within +-15 degrees and well saturated. Nothing
    // else in the scene comes close: the floor, grid and background are greys (saturation < 0.1)
    // and the joints are blue (hue ~210 degrees).
    const QColor color = QColor::fromRgb(rgb);
    const float hueDeg = color.hsvHueF() * 360.0f;
    return hueDeg >= 11.0f && hueDeg <= 41.0f && color.hsvSaturationF() >= 0.5f &&
           color.valueF() >= 0.25f;
}

BoneMask boneMask(const QImage& image) {
    BoneMask mask;
    mask.width = image.width();
    mask.height = image.height();
    mask.isBone.assign(static_cast<std::size_t>(mask.width) * static_cast<std::size_t>(mask.height),
                       false);
    double sumX = 0.0;
    double sumY = 0.0;
    for (int y = 0; y < mask.height; ++y) {
        for (int x = 0; x < mask.width; ++x) {
            if (isBoneColoured(image.pixel(x, y))) {
                mask.isBone[static_cast<std::size_t>(y * mask.width + x)] = true;
                ++mask.count;
                sumX += x;
                sumY += y;
            }
        }
    }
    if (mask.count > 0) {
        mask.centroidX = sumX / mask.count;
        mask.centroidY = sumY / mask.count;
    }
    return mask;
}

/// How many pixels are bone in exactly one of the two masks.
int differingPixels(const BoneMask& a, const BoneMask& b) {
    if (a.width != b.width || a.height != b.height) {
        return a.width * a.height;
    }
    int count = 0;
    for (std::size_t i = 0; i < a.isBone.size(); ++i) {
        count += a.isBone[i] != b.isBone[i] ? 1 : 0;
    }
    return count;
}

const rehab::motion::BodyModel& adultBody() {
    static const rehab::motion::BodyModel body = rehab::motion::BodyModel::fromHeight(1.75).value();
    return body;
}

rehab::motion::SkeletonPoints standing(const Eigen::Vector3d& pelvisM = kPelvisAtHipHeightM) {
    return rehab::motion::forwardKinematics(adultBody(), rehab::motion::Pose::neutral(pelvisM));
}

rehab::motion::SkeletonPoints rightForearmRaised() {
    // Elbow flexed 150 degrees about the forearm's right (z) axis: its distal end swings from
    // straight down to forward and up, and the hand goes with it.
    rehab::motion::Pose pose = rehab::motion::Pose::neutral(kPelvisAtHipHeightM);
    const Eigen::Quaterniond flexion(
        Eigen::AngleAxisd(150.0 * std::numbers::pi / 180.0, Eigen::Vector3d::UnitZ()));
    for (const Segment s : {Segment::ForearmR, Segment::HandR}) {
        pose.qWorldFromSegment[index(s)] = pose.qWorldFromSegment[index(s)] * flexion;
    }
    return rehab::motion::forwardKinematics(adultBody(), pose);
}

class SkeletonViewTest : public ::testing::Test {
protected:
    void SetUp() override {
        m_view.resize(800, 600);
        m_view.show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(&m_view));
    }

    /// One frame, read back; a null image if none arrived in time.
    QImage captureFrame() {
        const std::unique_ptr<Qt3DRender::QRenderCaptureReply> reply(m_view.requestCapture());
        if (!reply->isComplete()) {
            QSignalSpy completed(reply.get(), &Qt3DRender::QRenderCaptureReply::completed);
            if (!completed.wait(kCaptureTimeoutMs)) {
                return {};
            }
        }
        return reply->image();
    }

    /// A frame that certainly shows the latest change: the first capture after setSkeleton() or a
    /// camera move still shows the previous state (checked: it fails every test here), the second
    /// does not. Saved as `name`.
    QImage capture(const char* name) {
        QImage image = captureFrame();
        if (!image.isNull()) {
            image = captureFrame();
        }
        if (!image.isNull()) {
            const QString path = QDir(QDir::tempPath())
                                     .filePath(QStringLiteral("rehab_skeleton_view_%1.png")
                                                   .arg(QString::fromLatin1(name)));
            image.save(path);
            std::printf("[ image    ] %s\n", qPrintable(path));
        }
        return image;
    }

    SkeletonView m_view;
};

// A standing adult seen from 3.5 m in an 800x600 view is some 10,000 bone pixels (about 4 m of
// visible bone, 12 px wide). A fifth of that leaves room for occlusion and shading while staying
// far above the zero a scene without bones gives.
constexpr int kMinBonePixels = 2000;

TEST_F(SkeletonViewTest, ShowsOnlyTheFloorBeforeASkeletonIsSet) {
    const QImage image = capture("empty");
    ASSERT_FALSE(image.isNull()) << "no frame captured";
    EXPECT_EQ(boneMask(image).count, 0);
    // The floor, drawn unlit in the shade the Phong lighting gave it: (193, 196, 200) under the
    // two fixed lights is (190, 193, 197). The bottom centre of the default view is floor; 1 of
    // 255 covers the rounding of the shade to 8 bits.
    const QColor floor = image.pixelColor(image.width() / 2, image.height() - 20);
    EXPECT_NEAR(floor.red(), 190, 1);
    EXPECT_NEAR(floor.green(), 193, 1);
    EXPECT_NEAR(floor.blue(), 197, 1);
    // And a grid line crosses it somewhere: a darker grey on the bottom row.
    bool gridSeen = false;
    for (int x = 0; x < image.width() && !gridSeen; ++x) {
        const QColor c = image.pixelColor(x, image.height() - 20);
        gridSeen = c.red() < 175 && std::abs(c.red() - c.blue()) < 15;
    }
    EXPECT_TRUE(gridSeen);
}

TEST_F(SkeletonViewTest, DrawsTheBonesInTheBoneColour) {
    m_view.setSkeleton(standing());
    const QImage image = capture("standing");
    ASSERT_FALSE(image.isNull()) << "no frame captured";
    const int count = boneMask(image).count;
    std::printf("[ pixels   ] %d bone-coloured pixels\n", count);
    EXPECT_GT(count, kMinBonePixels);
}

TEST_F(SkeletonViewTest, ClearSkeletonHidesTheBonesAgain) {
    m_view.setSkeleton(standing());
    ASSERT_GT(boneMask(capture("before_clear")).count, kMinBonePixels);
    m_view.clearSkeleton();
    const QImage image = capture("cleared");
    ASSERT_FALSE(image.isNull()) << "no frame captured";
    EXPECT_EQ(boneMask(image).count, 0);
}

TEST_F(SkeletonViewTest, RaisingTheRightForearmChangesTheImage) {
    m_view.setSkeleton(standing());
    const BoneMask standingMask = boneMask(capture("arm_down"));
    m_view.setSkeleton(standing());
    const BoneMask againMask = boneMask(capture("arm_down_again"));
    m_view.setSkeleton(rightForearmRaised());
    const BoneMask raisedMask = boneMask(capture("arm_raised"));
    ASSERT_GT(standingMask.count, kMinBonePixels);
    ASSERT_GT(raisedMask.count, kMinBonePixels);

    std::printf("[ pixels   ] %d bone pixels changed by the same pose, %d by the raised forearm\n",
                differingPixels(standingMask, againMask),
                differingPixels(standingMask, raisedMask));
    // Rendering the same skeleton twice gives the same pixels (software OpenGL is deterministic;
    // the tolerance only allows for antialiased edge pixels on the hue boundary).
    EXPECT_LT(differingPixels(standingMask, againMask), 50);
    // The forearm and hand (some 0.45 m of bone, ~1,200 px) leave their place and appear in a new
    // one; even half hidden behind the body that changes well over 500 pixels.
    EXPECT_GT(differingPixels(standingMask, raisedMask), 500);
    // The image's y axis points down: a raised forearm lifts the bone pixels' centroid.
    EXPECT_LT(raisedMask.centroidY, standingMask.centroidY - 5.0);
}

TEST_F(SkeletonViewTest, CameraFollowsTheWalkingSubject) {
    const Eigen::Vector3d eastM(1.5, 0.0, 0.0);
    m_view.setSkeleton(standing());
    const BoneMask here = boneMask(capture("follow_start"));
    m_view.setSkeleton(standing(kPelvisAtHipHeightM + eastM));
    const BoneMask followed = boneMask(capture("follow_moved"));
    ASSERT_GT(here.count, kMinBonePixels);
    // The camera moved with the pelvis, so the figure stays where it was in the image.
    EXPECT_NEAR(followed.centroidX, here.centroidX, 5.0);
    EXPECT_LT(differingPixels(here, followed), 50);

    // Without following, 1.5 m sideways at 3.5 m shifts the figure by ~300 px; 100 is unmistakable.
    m_view.setFollowSubject(false);
    m_view.setSkeleton(standing(kPelvisAtHipHeightM + 2 * eastM));
    const BoneMask fixed = boneMask(capture("follow_off"));
    EXPECT_GT(std::abs(fixed.centroidX - followed.centroidX), 100.0);
}

TEST_F(SkeletonViewTest, EveryCameraPresetShowsTheFigure) {
    m_view.setSkeleton(standing());
    const std::pair<SkeletonView::CameraPreset, const char*> presets[] = {
        {SkeletonView::CameraPreset::Front, "preset_front"},
        {SkeletonView::CameraPreset::Side, "preset_side"},
        {SkeletonView::CameraPreset::Top, "preset_top"},
        {SkeletonView::CameraPreset::FrontSide, "preset_front_side"},
    };
    for (const auto& [preset, name] : presets) {
        m_view.setCameraPreset(preset);
        const QImage image = capture(name);
        ASSERT_FALSE(image.isNull()) << name;
        // From above the limbs are foreshortened to almost nothing; shoulders, hips and feet
        // remain, a few hundred pixels.
        const int minPixels = preset == SkeletonView::CameraPreset::Top ? 200 : kMinBonePixels;
        EXPECT_GT(boneMask(image).count, minPixels) << name;
    }
}

TEST_F(SkeletonViewTest, RightDragOrbitsTheCamera) {
    m_view.setSkeleton(standing());
    const BoneMask before = boneMask(capture("orbit_before"));
    ASSERT_GT(before.count, kMinBonePixels);

    // The orbit controller listens to the Qt 3D window inside the widget, not to the widget.
    Qt3DExtras::Qt3DWindow* window = nullptr;
    for (QWindow* candidate : QGuiApplication::allWindows()) {
        if (auto* view3d = qobject_cast<Qt3DExtras::Qt3DWindow*>(candidate)) {
            window = view3d;
        }
    }
    ASSERT_NE(window, nullptr);
    // The controller turns mouse movement into camera motion frame by frame; a capture between
    // the moves makes sure a frame runs after each.
    const QPoint start(window->width() / 2, window->height() / 2);
    QTest::mousePress(window, Qt::RightButton, {}, start);
    for (int step = 1; step <= 4; ++step) {
        QTest::mouseMove(window, start + QPoint(40 * step, 0));
        ASSERT_FALSE(captureFrame().isNull());
    }
    QTest::mouseRelease(window, Qt::RightButton, {}, start + QPoint(160, 0));
    const BoneMask after = boneMask(capture("orbit_after"));

    EXPECT_GT(after.count, kMinBonePixels) << "the subject left the view";
    EXPECT_GT(differingPixels(before, after), 500) << "the camera did not move";
}

/// The rows from the highest to the lowest bone pixel, 0 without any.
int boneExtentRows(const BoneMask& mask) {
    int top = -1;
    int bottom = -1;
    for (int y = 0; y < mask.height; ++y) {
        for (int x = 0; x < mask.width; ++x) {
            if (mask.isBone[static_cast<std::size_t>(y * mask.width + x)]) {
                top = top < 0 ? y : top;
                bottom = y;
                break;
            }
        }
    }
    return top < 0 ? 0 : bottom - top + 1;
}

rehab::motion::SkeletonPoints standingOnTheFloor(double heightM) {
    // As the pipeline stands a subject: the pelvis as high above the floor as the lowest point of
    // the neutral pose lies below it.
    const auto body = rehab::motion::BodyModel::fromHeight(heightM).value();
    const auto neutral = rehab::motion::forwardKinematics(body, rehab::motion::Pose::neutral());
    double lowestZ = 0.0;
    for (std::size_t i = 0; i < rehab::motion::kSegmentCount; ++i) {
        lowestZ = std::min({lowestZ, neutral.originM[i].z(), neutral.distalEndM[i].z()});
    }
    return rehab::motion::forwardKinematics(
        body, rehab::motion::Pose::neutral(Eigen::Vector3d(0.0, 0.0, -lowestZ)));
}

TEST_F(SkeletonViewTest, TheFigureIsAsTallAsThePatient) {
    m_view.setCameraPreset(SkeletonView::CameraPreset::Front);
    m_view.setSkeleton(standingOnTheFloor(1.50));
    const int shortRows = boneExtentRows(boneMask(capture("height_150")));
    m_view.setSkeleton(standingOnTheFloor(1.90));
    const int tallRows = boneExtentRows(boneMask(capture("height_190")));
    ASSERT_GT(shortRows, 100);
    const double ratio = static_cast<double>(tallRows) / shortRows;
    std::printf("[ height   ] %d rows at 1.50 m, %d at 1.90 m: ratio %.3f\n", shortRows, tallRows,
                ratio);
    // 1.90 / 1.50 = 1.267. 5 %: the camera looks from 3.5 m at a fixed 0.9 m, so perspective
    // stretches the taller figure's top a little (about 2 % here), and each extent is counted in
    // whole pixel rows with antialiased ends (1-2 rows of ~300).
    EXPECT_NEAR(ratio, 1.90 / 1.50, 0.05 * 1.90 / 1.50);
}

TEST_F(SkeletonViewTest, PresetButtonsMoveTheCamera) {
    m_view.setSkeleton(standing());
    for (const auto preset : {SkeletonView::CameraPreset::Front, SkeletonView::CameraPreset::Side,
                              SkeletonView::CameraPreset::Top}) {
        QToolButton* button = m_view.presetButton(preset);
        ASSERT_NE(button, nullptr);
        EXPECT_FALSE(button->text().isEmpty());
        button->click();
        const QVector3D eye = m_view.cameraPosition() - m_view.cameraViewCenter();
        // Scene frame: x east, y up, z south; the subject faces north (-z).
        switch (preset) {
        case SkeletonView::CameraPreset::Front:
            EXPECT_LT(eye.z(), -3.0f) << "the front camera stands north of the subject";
            break;
        case SkeletonView::CameraPreset::Side:
            EXPECT_GT(eye.x(), 3.0f) << "the side camera stands east, at the subject's right";
            break;
        case SkeletonView::CameraPreset::Top:
            EXPECT_GT(eye.y(), 3.0f) << "the top camera looks down";
            break;
        case SkeletonView::CameraPreset::FrontSide:
            break;
        }
    }
    // And the figure is in the picture from above.
    EXPECT_GT(boneMask(capture("button_top")).count, 200);
}

// Not a timed assertion (figures belong in docs, see STYLE): reports how many pose updates per
// second reach the screen, each one rendered and read back, as a lower bound on the display rate.
TEST_F(SkeletonViewTest, ReportsTheRenderRate) {
    const rehab::motion::SkeletonPoints poses[] = {standing(), rightForearmRaised()};
    ASSERT_FALSE(capture("rate_warm_up").isNull());
    constexpr int kFrames = 30;
    QElapsedTimer timer;
    timer.start();
    for (int i = 0; i < kFrames; ++i) {
        m_view.setSkeleton(poses[i % 2]);
        ASSERT_FALSE(captureFrame().isNull());
    }
    const double seconds = static_cast<double>(timer.nsecsElapsed()) * 1e-9;
    std::printf("[ rate     ] %.1f frames/s (setSkeleton + render + capture, %dx%d)\n",
                kFrames / seconds, m_view.width(), m_view.height());
}

} // namespace

int main(int argc, char** argv) {
    // The view needs a QApplication (widgets) and Qt 3D an X server: ctest runs this under
    // xvfb-run with QT_QPA_PLATFORM=offscreen and QT3D_RENDERER=opengl.
    QApplication app(argc, argv);
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}

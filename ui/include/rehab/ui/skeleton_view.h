// The live 3D skeleton view: the subject's 16 bones, their joints and the head drawn as a stick
// figure over a floor with a 1 m grid (Qt 3D, as in the paper's Fig. 12), with an orbiting camera
// (right-drag or Alt+left-drag orbits, the wheel zooms) and camera presets chosen by buttons above
// the view (front, side, top, and the default three-quarter view).
//
// Proportions: the figure is drawn exactly from the points handed in; the live pipeline and the
// playback compute them with the body model sized from the patient's height
// (BodyModel::fromHeight, SessionController::setSubjectHeight), so nothing is rescaled here.
//
// The view pulls nothing itself: the owner hands it the latest SkeletonPoints at display rate (a
// QTimer in the main window), and setSkeleton() only moves the entities built once in the
// constructor.
//
// Coordinates: the motion core's world frame is East-North-Up in metres (z up). Qt 3D is x right,
// y up, z towards the viewer, so a world point (e, n, u) is drawn at (e, u, -n): up stays up, the
// floor is the plane u = 0, and a subject facing north faces -z.
//
// Renderer: Qt 3D's RHI renderer in Qt 6.4 returns flipped or empty images from QRenderCapture, so
// the constructor selects the OpenGL renderer (QT3D_RENDERER=opengl) unless the environment already
// chose one. That is process-wide and read once, when the first Qt 3D window is created.
#pragma once

#include "rehab/motion/body_model.h"
#include "rehab/motion/pose.h"

#include <QColor>
#include <QVector3D>
#include <QWidget>
#include <array>
#include <optional>

QT_BEGIN_NAMESPACE
class QToolButton;
QT_END_NAMESPACE

namespace Qt3DCore {
class QEntity;
class QTransform;
} // namespace Qt3DCore

namespace Qt3DRender {
class QCamera;
class QRenderCapture;
class QRenderCaptureReply;
} // namespace Qt3DRender

namespace Qt3DExtras {
class Qt3DWindow;
} // namespace Qt3DExtras

namespace rehab::ui {

/// Keeps the large buffers of software OpenGL in the heap instead of fresh mmap()s. Mesa's
/// llvmpipe allocates a frame-sized buffer (about 2 MB) on every buffer swap and frees it again.
/// glibc serves such a block from mmap() or from the heap depending on a threshold it adjusts
/// itself as the program runs, so one start of the program drew at 31 frames/s and the next at
/// 13-17, spending the difference in page faults and zeroing pages. Fixing the threshold at 32 MB
/// makes every start the fast one (docs/performance.md, "3D view"). Call it once, first thing in
/// main(); the cost is that up to a few frames' worth of freed memory stays with the process.
void keepLargeBuffersInHeap();

class SkeletonView : public QWidget {
    Q_OBJECT

public:
    /// Where the camera looks from; every preset aims 3.5 m away at mid-body height (0.9 m) above
    /// the pelvis.
    enum class CameraPreset {
        FrontSide, ///< the default: in front of the subject, 35 degrees to their right, from above
        Front,     ///< facing the subject: frontal-plane movements (abduction) read true
        Side,      ///< from the subject's right: sagittal-plane movements (flexion) read true
        Top,       ///< from above, the subject's front towards the top of the image
    };
    Q_ENUM(CameraPreset)

    explicit SkeletonView(QWidget* parent = nullptr);
    ~SkeletonView() override;

    /// Moves the figure to `points` (world frame, metres) and shows it. Cheap enough for every
    /// display frame: only transforms change, nothing is created.
    void setSkeleton(const rehab::motion::SkeletonPoints& points);
    /// Hides the figure again, leaving the floor (e.g. when a session ends).
    void clearSkeleton();
    bool hasSkeleton() const { return m_hasSkeleton; }

    /// Puts the camera at a preset around the subject, discarding the user's orbit and zoom.
    void setCameraPreset(CameraPreset preset);
    /// The button above the 3D area that selects a preset (objectName "cameraPreset<Name>", e.g.
    /// "cameraPresetFront").
    QToolButton* presetButton(CameraPreset preset) const;
    /// Where the camera is and what it looks at (scene frame: x east, y up, z south), for tests.
    QVector3D cameraPosition() const;
    QVector3D cameraViewCenter() const;
    /// Whether the camera moves horizontally with the pelvis (on by default) so a walking subject
    /// stays in view. Following keeps the user's orbit and zoom: the camera is moved, not re-aimed.
    void setFollowSubject(bool follow);
    bool followSubject() const { return m_followSubject; }

    /// Asks for an image of the next rendered frame. The caller owns the reply: wait for its
    /// completed() signal, then read image() (the 3D area at the window's device pixel size). Only
    /// a visible (exposed) view renders, so a hidden view's reply never completes.
    /// Qt 3D draws a frame one step behind the scene: the image answering the first request after
    /// setSkeleton() or a camera change still shows the previous state. Request again once that
    /// reply has completed to be sure the change is in the picture.
    [[nodiscard]] Qt3DRender::QRenderCaptureReply* requestCapture();
    /// Where the 3D area (what requestCapture() images) lies in this widget: below the preset
    /// buttons. A screenshot of the window pastes the captured image there.
    QRect renderAreaRect() const;

    /// The colour of the bones, used nowhere else in the scene, so that screenshot tests can find
    /// them.
    static QColor boneColor();
    /// The colour of the joint spheres and the head.
    static QColor jointColor();
    /// The background behind the floor.
    static QColor backgroundColor();

protected:
    void changeEvent(QEvent* event) override;

private:
    void retranslate();
    void buildScene();
    void buildFloor(Qt3DCore::QEntity* parent);
    void buildSkeleton(Qt3DCore::QEntity* parent);
    void followPelvis();

    std::array<QToolButton*, 4> m_presetButtons{};
    Qt3DExtras::Qt3DWindow* m_window = nullptr;
    QWidget* m_container = nullptr;
    Qt3DCore::QEntity* m_root = nullptr;
    Qt3DCore::QEntity* m_skeletonRoot = nullptr;
    Qt3DRender::QCamera* m_camera = nullptr;
    Qt3DRender::QRenderCapture* m_capture = nullptr;

    std::array<std::optional<motion::Segment>, motion::kSegmentCount> m_parent{};
    /// Indexed by segment; none for the head, which the head sphere draws.
    std::array<Qt3DCore::QTransform*, motion::kSegmentCount> m_boneTransforms{};
    std::array<Qt3DCore::QTransform*, motion::kSegmentCount> m_jointTransforms{};
    /// Girdle links, from a segment's origin to its parent's skeleton, indexed by the child
    /// segment.
    std::array<Qt3DCore::QEntity*, motion::kSegmentCount> m_linkEntities{};
    std::array<Qt3DCore::QTransform*, motion::kSegmentCount> m_linkTransforms{};
    Qt3DCore::QTransform* m_headTransform = nullptr;

    bool m_hasSkeleton = false;
    bool m_followSubject = true;
    /// The horizontal point (scene coordinates, y = 0) the camera is currently centred on.
    QVector3D m_anchor;
    /// The last pelvis position drawn, in scene coordinates.
    QVector3D m_pelvis;
};

} // namespace rehab::ui

// The live 3D skeleton view (see the header for the coordinate mapping and the renderer choice).
#include "rehab/ui/skeleton_view.h"

#include <QByteArray>
#include <QEvent>
#include <QHBoxLayout>
#include <QQuaternion>
#include <QToolButton>
#include <QVBoxLayout>
#include <Qt3DCore/QAttribute>
#include <Qt3DCore/QBuffer>
#include <Qt3DCore/QEntity>
#include <Qt3DCore/QGeometry>
#include <Qt3DCore/QTransform>
#include <Qt3DExtras/QCylinderMesh>
#include <Qt3DExtras/QOrbitCameraController>
#include <Qt3DExtras/QPhongMaterial>
#include <Qt3DExtras/QPlaneMesh>
#include <Qt3DExtras/QSphereMesh>
#include <Qt3DExtras/Qt3DWindow>
#include <Qt3DRender/QCamera>
#include <Qt3DRender/QCameraSelector>
#include <Qt3DRender/QClearBuffers>
#include <Qt3DRender/QDirectionalLight>
#include <Qt3DRender/QEffect>
#include <Qt3DRender/QGeometryRenderer>
#include <Qt3DRender/QGraphicsApiFilter>
#include <Qt3DRender/QMaterial>
#include <Qt3DRender/QParameter>
#include <Qt3DRender/QRenderCapture>
#include <Qt3DRender/QRenderPass>
#include <Qt3DRender/QRenderSettings>
#include <Qt3DRender/QRenderSurfaceSelector>
#include <Qt3DRender/QShaderProgram>
#include <Qt3DRender/QTechnique>
#include <Qt3DRender/QViewport>
#include <algorithm>
#include <cmath>
#include <malloc.h>
#include <vector>

namespace rehab::ui {

namespace {

using motion::index;
using motion::kSegmentCount;
using motion::Segment;

// Sizes are for an adult seen from 3.5 m: bones read as limbs, joints as knobs just wider than
// them.
constexpr float kBoneRadiusM = 0.025f;
constexpr float kLinkRadiusScale = 0.8f; // girdle links are drawn a little thinner than bones
constexpr float kJointRadiusM = 0.035f;
constexpr float kHeadRadiusMinM = 0.07f;
constexpr float kHeadRadiusMaxM = 0.13f;
// Below this a child's origin counts as sitting on its parent's skeleton and needs no link.
constexpr float kLinkGapM = 0.01f;
// A bone shorter than this has no usable direction; it is drawn as a point.
constexpr float kMinBoneLengthM = 1e-4f;

constexpr float kFloorSizeM = 10.0f;
constexpr float kGridSpacingM = 1.0f;
// Grid lines sit just above the floor plane so that they never z-fight with it.
constexpr float kGridLiftM = 0.003f;
// Grid vertices: a position each.
constexpr unsigned kFloatsPerVertex = 3;
// Surface colours of the floor and its grid, lit like the figure's materials: displayed as
// (190, 193, 197) and (149, 153, 158) under the lights below (see floorShade()).
const QColor kFloorColor(193, 196, 200);
const QColor kGridColor(152, 156, 161);
constexpr float kFloorAmbient = 0.4f;

// Travel directions of the lights (scene frame). The key light comes from above the default
// camera (in front of the subject, to their right), the fill from behind their left shoulder.
const QVector3D kKeyLightDirection(-0.5f, -0.7f, 0.6f);
constexpr float kKeyLightIntensity = 0.6f;
const QVector3D kFillLightDirection(0.6f, -0.6f, -0.5f);
constexpr float kFillLightIntensity = 0.3f;

constexpr float kCameraDistanceM = 3.5f;
// The camera aims at mid-body height rather than at the pelvis so the whole adult figure, feet to
// head, fits the default 40 degree field of view.
constexpr float kViewCentreHeightM = 0.9f;
constexpr float kFieldOfViewDeg = 40.0f;
constexpr float kNearPlaneM = 0.05f;
constexpr float kFarPlaneM = 100.0f;

// Qt3DExtras' cylinder runs along its local y axis.
const QVector3D kCylinderAxis(0.0f, 1.0f, 0.0f);

QVector3D toScene(const Eigen::Vector3d& enuM) {
    return {static_cast<float>(enuM.x()), static_cast<float>(enuM.z()),
            static_cast<float>(-enuM.y())};
}

bool isFinite(const motion::SkeletonPoints& points) {
    return std::all_of(points.originM.begin(), points.originM.end(),
                       [](const Eigen::Vector3d& p) { return p.allFinite(); }) &&
           std::all_of(points.distalEndM.begin(), points.distalEndM.end(),
                       [](const Eigen::Vector3d& p) { return p.allFinite(); });
}

/// Stretches a unit-length cylinder from `from` to `to`. Scaling, not a new mesh length, keeps
/// the per-frame update to three transform properties.
void placeCylinder(Qt3DCore::QTransform& transform, const QVector3D& from, const QVector3D& to,
                   float radiusScale = 1.0f) {
    const QVector3D axis = to - from;
    const float length = axis.length();
    transform.setTranslation((from + to) * 0.5f);
    transform.setRotation(length > kMinBoneLengthM
                              ? QQuaternion::rotationTo(kCylinderAxis, axis / length)
                              : QQuaternion());
    transform.setScale3D(QVector3D(radiusScale, std::max(length, kMinBoneLengthM), radiusScale));
}

/// Where the camera sits relative to the point it looks at, and its up vector (scene frame).
struct CameraPlacement {
    QVector3D offset;
    QVector3D up;
};

CameraPlacement placementFor(SkeletonView::CameraPreset preset) {
    // Azimuth from the subject's front (north, scene -z) towards their right (east, scene +x),
    // elevation above the horizon.
    const auto around = [](float azimuthDeg, float elevationDeg) {
        const float az = qDegreesToRadians(azimuthDeg);
        const float el = qDegreesToRadians(elevationDeg);
        return CameraPlacement{kCameraDistanceM * QVector3D(std::cos(el) * std::sin(az),
                                                            std::sin(el),
                                                            -std::cos(el) * std::cos(az)),
                               QVector3D(0.0f, 1.0f, 0.0f)};
    };
    switch (preset) {
    case SkeletonView::CameraPreset::Front:
        return around(0.0f, 8.0f);
    case SkeletonView::CameraPreset::Side:
        return around(90.0f, 8.0f);
    case SkeletonView::CameraPreset::Top:
        // Straight down; "up" in the image is north, the way a subject at rest faces.
        return {QVector3D(0.0f, kCameraDistanceM, 0.0f), QVector3D(0.0f, 0.0f, -1.0f)};
    case SkeletonView::CameraPreset::FrontSide:
        break;
    }
    return around(35.0f, 15.0f);
}

/// Qt 3D's Phong shader computes diffuse * (ambient + sum of lights) + specular * highlight: with a
/// grey ambient, shading only scales the colour, so its hue survives from the lit side to the
/// shadowed one. `ambientLevel` is the fraction of the colour an unlit surface keeps.
Qt3DExtras::QPhongMaterial* makeMaterial(const QColor& color, float ambientLevel, float highlight,
                                         Qt3DCore::QNode* parent) {
    auto* material = new Qt3DExtras::QPhongMaterial(parent);
    material->setAmbient(QColor::fromRgbF(ambientLevel, ambientLevel, ambientLevel));
    material->setDiffuse(color);
    material->setSpecular(QColor::fromRgbF(highlight, highlight, highlight));
    material->setShininess(40.0f);
    return material;
}

/// What Qt 3D's Phong shader (above) makes of `color` on a surface facing straight up under the
/// two fixed lights: a flat floor has this one shade from every camera position.
QColor floorShade(const QColor& color) {
    const QVector3D up(0.0f, 1.0f, 0.0f);
    const auto lit = [&up](const QVector3D& travel, float intensity) {
        return intensity * std::max(0.0f, QVector3D::dotProduct(up, -travel.normalized()));
    };
    const float shade = kFloorAmbient + lit(kKeyLightDirection, kKeyLightIntensity) +
                        lit(kFillLightDirection, kFillLightIntensity);
    const auto channel = [shade](float c) {
        return std::min(1.0f, c * shade);
    };
    return QColor::fromRgbF(channel(color.redF()), channel(color.greenF()), channel(color.blueF()));
}

/// One colour, no lighting: the floor and grid with their floorShade() already applied. With
/// software OpenGL the floor covers half the picture, and the Phong shader on it cost about
/// 13 ms of the 35 ms a frame took (docs/performance.md, "3D view"); this shader costs next to
/// nothing and draws the same pixels.
Qt3DRender::QMaterial* makeFlatMaterial(const QColor& color, Qt3DCore::QNode* parent) {
    auto* material = new Qt3DRender::QMaterial(parent);
    material->addParameter(new Qt3DRender::QParameter(QStringLiteral("flatColor"), color));
    auto* effect = new Qt3DRender::QEffect(material);
    const auto addTechnique = [effect](Qt3DRender::QGraphicsApiFilter::Api api,
                                       Qt3DRender::QGraphicsApiFilter::OpenGLProfile profile,
                                       int major, int minor, const char* vertex,
                                       const char* fragment) {
        auto* technique = new Qt3DRender::QTechnique(effect);
        technique->graphicsApiFilter()->setApi(api);
        technique->graphicsApiFilter()->setProfile(profile);
        technique->graphicsApiFilter()->setMajorVersion(major);
        technique->graphicsApiFilter()->setMinorVersion(minor);
        auto* program = new Qt3DRender::QShaderProgram(technique);
        program->setVertexShaderCode(QByteArray(vertex));
        program->setFragmentShaderCode(QByteArray(fragment));
        auto* pass = new Qt3DRender::QRenderPass(technique);
        pass->setShaderProgram(program);
        technique->addRenderPass(pass);
        effect->addTechnique(technique);
    };
    addTechnique(Qt3DRender::QGraphicsApiFilter::OpenGL,
                 Qt3DRender::QGraphicsApiFilter::CoreProfile, 3, 2,
                 "#version 150 core\n"
                 "in vec3 vertexPosition;\n"
                 "uniform mat4 modelViewProjection;\n"
                 "void main() { gl_Position = modelViewProjection * vec4(vertexPosition, 1.0); }\n",
                 "#version 150 core\n"
                 "uniform vec4 flatColor;\n"
                 "out vec4 fragColor;\n"
                 "void main() { fragColor = flatColor; }\n");
    addTechnique(Qt3DRender::QGraphicsApiFilter::OpenGLES,
                 Qt3DRender::QGraphicsApiFilter::NoProfile, 2, 0,
                 "attribute vec3 vertexPosition;\n"
                 "uniform mat4 modelViewProjection;\n"
                 "void main() { gl_Position = modelViewProjection * vec4(vertexPosition, 1.0); }\n",
                 "precision mediump float;\n"
                 "uniform vec4 flatColor;\n"
                 "void main() { gl_FragColor = flatColor; }\n");
    material->setEffect(effect);
    return material;
}

Qt3DCore::QEntity* makeEntity(Qt3DCore::QEntity* parent, Qt3DCore::QComponent* mesh,
                              Qt3DCore::QComponent* material, Qt3DCore::QTransform** transform) {
    auto* entity = new Qt3DCore::QEntity(parent);
    *transform = new Qt3DCore::QTransform(entity);
    entity->addComponent(mesh);
    entity->addComponent(material);
    entity->addComponent(*transform);
    return entity;
}

} // namespace

void keepLargeBuffersInHeap() {
    // Setting either threshold turns off glibc's own adjustment of both.
    constexpr int kThresholdBytes = 32 * 1024 * 1024;
    mallopt(M_MMAP_THRESHOLD, kThresholdBytes);
    mallopt(M_TRIM_THRESHOLD, 2 * kThresholdBytes);
}

SkeletonView::SkeletonView(QWidget* parent)
    : QWidget(parent) {
    if (qEnvironmentVariableIsEmpty("QT3D_RENDERER")) {
        qputenv("QT3D_RENDERER", "opengl");
    }
    for (std::size_t i = 0; i < kSegmentCount; ++i) {
        m_parent[i] = motion::segmentInfo(static_cast<Segment>(i)).parent;
    }

    m_window = new Qt3DExtras::Qt3DWindow();
    // Frames are drawn when something changed (a new pose, the camera, a capture request) instead
    // of continuously: software OpenGL would otherwise spend a core on an unchanged picture.
    m_window->renderSettings()->setRenderPolicy(Qt3DRender::QRenderSettings::OnDemand);
    auto* container = QWidget::createWindowContainer(m_window, this);
    m_container = container;
    container->setMinimumSize(160, 120);
    container->setFocusPolicy(Qt::StrongFocus);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(2);
    auto* presets = new QHBoxLayout;
    presets->setContentsMargins(2, 2, 2, 0);
    const std::pair<CameraPreset, const char*> presetNames[] = {
        {CameraPreset::Front, "cameraPresetFront"},
        {CameraPreset::Side, "cameraPresetSide"},
        {CameraPreset::Top, "cameraPresetTop"},
        {CameraPreset::FrontSide, "cameraPresetFrontSide"},
    };
    for (const auto& [preset, name] : presetNames) {
        auto* button = new QToolButton(this);
        button->setObjectName(QString::fromLatin1(name));
        button->setAutoRaise(true);
        button->setFocusPolicy(Qt::NoFocus);
        connect(button, &QToolButton::clicked, this, [this, p = preset] { setCameraPreset(p); });
        m_presetButtons[static_cast<std::size_t>(preset)] = button;
        presets->addWidget(button);
    }
    presets->addStretch(1);
    layout->addLayout(presets);
    layout->addWidget(container, 1);
    retranslate();

    buildScene();
    setCameraPreset(CameraPreset::FrontSide);
}

SkeletonView::~SkeletonView() = default;

void SkeletonView::retranslate() {
    const auto label = [this](CameraPreset preset, const QString& text, const QString& tip) {
        QToolButton* button = m_presetButtons[static_cast<std::size_t>(preset)];
        button->setText(text);
        button->setToolTip(tip);
    };
    label(CameraPreset::Front, tr("Front"),
          tr("View the subject from the front: abduction and lateral bending read true"));
    label(CameraPreset::Side, tr("Side"),
          tr("View the subject from their right: flexion and extension read true"));
    label(CameraPreset::Top, tr("Top"), tr("View the subject from above"));
    label(CameraPreset::FrontSide, tr("3/4"),
          tr("The default view from the front right, slightly above. Drag with the right mouse "
             "button to orbit, scroll to zoom."));
}

void SkeletonView::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
    }
    QWidget::changeEvent(event);
}

QToolButton* SkeletonView::presetButton(CameraPreset preset) const {
    return m_presetButtons[static_cast<std::size_t>(preset)];
}

QVector3D SkeletonView::cameraPosition() const {
    return m_camera->position();
}

QVector3D SkeletonView::cameraViewCenter() const {
    return m_camera->viewCenter();
}

QColor SkeletonView::boneColor() {
    return {230, 110, 20};
}
QColor SkeletonView::jointColor() {
    return {120, 180, 235};
}
QColor SkeletonView::backgroundColor() {
    return {0xe8, 0xec, 0xef};
}

void SkeletonView::buildScene() {
    m_root = new Qt3DCore::QEntity();

    m_camera = m_window->camera();
    m_camera->lens()->setPerspectiveProjection(kFieldOfViewDeg, 4.0f / 3.0f, kNearPlaneM,
                                               kFarPlaneM);
    // Directional lights only, fixed in the world: a flat floor then has one shade from every
    // camera angle (a lamp at the camera would make it glare from above). A key light from the
    // default camera's side and a weaker fill from behind the other shoulder leave no bone unlit.
    const auto addLight = [this](const QVector3D& direction, float intensity) {
        auto* light = new Qt3DRender::QDirectionalLight(m_root);
        light->setWorldDirection(direction.normalized());
        light->setIntensity(intensity);
        m_root->addComponent(light);
    };
    addLight(kKeyLightDirection, kKeyLightIntensity);
    addLight(kFillLightDirection, kFillLightIntensity);

    auto* controller = new Qt3DExtras::QOrbitCameraController(m_root);
    controller->setCamera(m_camera);
    controller->setLinearSpeed(4.0f);
    controller->setLookSpeed(180.0f);
    controller->setZoomInLimit(0.5f);

    buildFloor(m_root);
    m_skeletonRoot = new Qt3DCore::QEntity(m_root);
    buildSkeleton(m_skeletonRoot);
    m_skeletonRoot->setEnabled(false);

    // The frame graph is spelled out, not QForwardRenderer's, so that a QRenderCapture sits on the
    // one branch that draws everything.
    auto* surfaceSelector = new Qt3DRender::QRenderSurfaceSelector();
    surfaceSelector->setSurface(m_window);
    auto* viewport = new Qt3DRender::QViewport(surfaceSelector);
    viewport->setNormalizedRect(QRectF(0.0, 0.0, 1.0, 1.0));
    auto* cameraSelector = new Qt3DRender::QCameraSelector(viewport);
    cameraSelector->setCamera(m_camera);
    auto* clearBuffers = new Qt3DRender::QClearBuffers(cameraSelector);
    clearBuffers->setBuffers(Qt3DRender::QClearBuffers::ColorDepthBuffer);
    clearBuffers->setClearColor(backgroundColor());
    m_capture = new Qt3DRender::QRenderCapture(clearBuffers);
    m_window->setActiveFrameGraph(surfaceSelector);

    m_window->setRootEntity(m_root);
}

void SkeletonView::buildFloor(Qt3DCore::QEntity* parent) {
    auto* floor = new Qt3DCore::QEntity(parent);
    auto* plane = new Qt3DExtras::QPlaneMesh(floor);
    plane->setWidth(kFloorSizeM);
    plane->setHeight(kFloorSizeM);
    floor->addComponent(plane);
    floor->addComponent(makeFlatMaterial(floorShade(kFloorColor), floor));

    const int linesPerAxis = static_cast<int>(kFloorSizeM / kGridSpacingM) + 1;
    const float half = kFloorSizeM / 2.0f;
    std::vector<float> vertices;
    vertices.reserve(static_cast<std::size_t>(linesPerAxis) * 4 * kFloatsPerVertex);
    const auto addVertex = [&vertices](float x, float z) {
        vertices.insert(vertices.end(), {x, kGridLiftM, z});
    };
    for (int i = 0; i < linesPerAxis; ++i) {
        const float at = -half + static_cast<float>(i) * kGridSpacingM;
        addVertex(at, -half);
        addVertex(at, half);
        addVertex(-half, at);
        addVertex(half, at);
    }

    auto* grid = new Qt3DCore::QEntity(parent);
    auto* geometry = new Qt3DCore::QGeometry(grid);
    auto* buffer = new Qt3DCore::QBuffer(geometry);
    buffer->setData(QByteArray(reinterpret_cast<const char*>(vertices.data()),
                               static_cast<qsizetype>(vertices.size() * sizeof(float))));
    const auto addAttribute = [&](const QString& name, unsigned offset) {
        auto* attribute = new Qt3DCore::QAttribute(geometry);
        attribute->setName(name);
        attribute->setAttributeType(Qt3DCore::QAttribute::VertexAttribute);
        attribute->setVertexBaseType(Qt3DCore::QAttribute::Float);
        attribute->setVertexSize(3);
        attribute->setBuffer(buffer);
        attribute->setByteStride(kFloatsPerVertex * sizeof(float));
        attribute->setByteOffset(offset);
        attribute->setCount(static_cast<unsigned>(vertices.size() / kFloatsPerVertex));
        geometry->addAttribute(attribute);
    };
    addAttribute(Qt3DCore::QAttribute::defaultPositionAttributeName(), 0);
    auto* lines = new Qt3DRender::QGeometryRenderer(grid);
    lines->setGeometry(geometry);
    lines->setPrimitiveType(Qt3DRender::QGeometryRenderer::Lines);
    grid->addComponent(lines);
    grid->addComponent(makeFlatMaterial(floorShade(kGridColor), grid));
}

void SkeletonView::buildSkeleton(Qt3DCore::QEntity* parent) {
    // One mesh and one material per kind, shared by all entities of that kind.
    auto* boneMesh = new Qt3DExtras::QCylinderMesh(parent);
    boneMesh->setRadius(kBoneRadiusM);
    boneMesh->setLength(1.0f);
    boneMesh->setRings(2);
    boneMesh->setSlices(16);
    auto* jointMesh = new Qt3DExtras::QSphereMesh(parent);
    jointMesh->setRadius(kJointRadiusM);
    jointMesh->setRings(12);
    jointMesh->setSlices(16);
    auto* headMesh = new Qt3DExtras::QSphereMesh(parent);
    headMesh->setRadius(1.0f);
    headMesh->setRings(20);
    headMesh->setSlices(24);
    // Strong ambient and no highlight on the bones: from any orbit angle they stay recognisably
    // the bone colour, which screenshot tests rely on. The joints may shine; they are round.
    auto* boneMaterial = makeMaterial(boneColor(), 0.45f, 0.0f, parent);
    auto* jointMaterial = makeMaterial(jointColor(), 0.4f, 0.25f, parent);

    for (std::size_t i = 0; i < kSegmentCount; ++i) {
        // The head sphere stands for the head's bone, which would only poke out of it.
        if (i != index(Segment::Head)) {
            makeEntity(parent, boneMesh, boneMaterial, &m_boneTransforms[i]);
        }
        makeEntity(parent, jointMesh, jointMaterial, &m_jointTransforms[i]);
        if (m_parent[i]) {
            m_linkEntities[i] = makeEntity(parent, boneMesh, boneMaterial, &m_linkTransforms[i]);
        }
    }
    makeEntity(parent, headMesh, jointMaterial, &m_headTransform);
}

void SkeletonView::setSkeleton(const motion::SkeletonPoints& points) {
    // A diverged fusion filter must not blank the figure: keep the last good one instead.
    if (!isFinite(points)) {
        return;
    }
    for (std::size_t i = 0; i < kSegmentCount; ++i) {
        const QVector3D origin = toScene(points.originM[i]);
        if (m_boneTransforms[i] != nullptr) {
            placeCylinder(*m_boneTransforms[i], origin, toScene(points.distalEndM[i]));
        }
        m_jointTransforms[i]->setTranslation(origin);

        if (!m_parent[i]) {
            continue;
        }
        // Shoulders hang off the top of the thorax and hips off the pelvis origin: link each child
        // to whichever end of its parent's bone is nearer.
        const std::size_t p = index(*m_parent[i]);
        const QVector3D parentOrigin = toScene(points.originM[p]);
        const QVector3D parentEnd = toScene(points.distalEndM[p]);
        const QVector3D& nearer =
            origin.distanceToPoint(parentOrigin) <= origin.distanceToPoint(parentEnd) ? parentOrigin
                                                                                      : parentEnd;
        const bool needsLink = origin.distanceToPoint(nearer) > kLinkGapM;
        m_linkEntities[i]->setEnabled(needsLink);
        if (needsLink) {
            placeCylinder(*m_linkTransforms[i], nearer, origin, kLinkRadiusScale);
        }
    }

    const QVector3D headBase = toScene(points.originM[index(Segment::Head)]);
    const QVector3D headTop = toScene(points.distalEndM[index(Segment::Head)]);
    m_headTransform->setTranslation((headBase + headTop) * 0.5f);
    m_headTransform->setScale(
        std::clamp(0.5f * headBase.distanceToPoint(headTop), kHeadRadiusMinM, kHeadRadiusMaxM));

    m_pelvis = toScene(points.originM[index(Segment::Pelvis)]);
    if (m_followSubject) {
        followPelvis();
    }
    m_hasSkeleton = true;
    m_skeletonRoot->setEnabled(true);
}

void SkeletonView::clearSkeleton() {
    m_hasSkeleton = false;
    m_skeletonRoot->setEnabled(false);
}

void SkeletonView::setCameraPreset(CameraPreset preset) {
    m_anchor = m_hasSkeleton ? QVector3D(m_pelvis.x(), 0.0f, m_pelvis.z()) : QVector3D();
    const QVector3D centre = m_anchor + QVector3D(0.0f, kViewCentreHeightM, 0.0f);
    const CameraPlacement placement = placementFor(preset);
    m_camera->setUpVector(placement.up);
    m_camera->setViewCenter(centre);
    m_camera->setPosition(centre + placement.offset);
}

void SkeletonView::setFollowSubject(bool follow) {
    m_followSubject = follow;
    if (follow && m_hasSkeleton) {
        followPelvis();
    }
}

void SkeletonView::followPelvis() {
    // Move camera and view centre together by the pelvis's horizontal displacement: the orbit and
    // zoom the user chose stay as they are, and the subject's height does not bob the camera.
    const QVector3D target(m_pelvis.x(), 0.0f, m_pelvis.z());
    const QVector3D delta = target - m_anchor;
    if (delta.isNull()) {
        return;
    }
    m_camera->translateWorld(delta, Qt3DRender::QCamera::TranslateViewCenter);
    m_anchor = target;
}

QRect SkeletonView::renderAreaRect() const {
    return m_container->geometry();
}

Qt3DRender::QRenderCaptureReply* SkeletonView::requestCapture() {
    return m_capture->requestCapture();
}

} // namespace rehab::ui

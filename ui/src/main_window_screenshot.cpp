// The main window's screenshot (`rehabmotion --screenshot`, the docs' images): the window grabbed
// with every visible 3D view captured on its render thread and painted over it.
#include "rehab/ui/main_window.h"
#include "rehab/ui/skeleton_view.h"

#include <QPainter>
#include <QPixmap>
#include <Qt3DRender/QRenderCaptureReply>
#include <memory>
#include <utility>
#include <vector>

namespace rehab::ui {

void MainWindow::saveScreenshot(const QString& filePath, std::function<void(Result<void>)> done) {
    // Every 3D view on screen (the capture page's, the replay page's) is captured on its render
    // thread; the window is grabbed and the views painted over it once all frames are in.
    struct Pending {
        std::vector<std::pair<SkeletonView*, QImage>> views;
        int outstanding = 0;
        QString filePath;
        std::function<void(Result<void>)> done;
    };
    auto pending = std::make_shared<Pending>();
    pending->filePath = filePath;
    pending->done = std::move(done);
    const auto finish = [this, pending] {
        QPixmap window = grab();
        {
            QPainter painter(&window);
            for (const auto& [view, image] : pending->views) {
                painter.drawImage(QRect(view->mapTo(this, QPoint(0, 0)), view->size()), image);
            }
        }
        if (!window.save(pending->filePath)) {
            pending->done(
                fail("Could not write the screenshot to " + pending->filePath.toStdString()));
            return;
        }
        pending->done({});
    };
    for (SkeletonView* view : findChildren<SkeletonView*>()) {
        if (!view->isVisible()) {
            continue;
        }
        Qt3DRender::QRenderCaptureReply* reply = view->requestCapture();
        if (reply == nullptr) {
            pending->done(fail("The 3D view cannot be captured."));
            return;
        }
        const std::size_t slot = pending->views.size();
        pending->views.emplace_back(view, QImage());
        ++pending->outstanding;
        connect(reply, &Qt3DRender::QRenderCaptureReply::completed, this,
                [reply, slot, pending, finish] {
                    pending->views[slot].second = reply->image();
                    reply->deleteLater();
                    if (--pending->outstanding == 0) {
                        finish();
                    }
                });
    }
    if (pending->outstanding == 0) {
        finish();
    }
}

} // namespace rehab::ui

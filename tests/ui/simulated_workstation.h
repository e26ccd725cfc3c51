// The workstation of the UI workflow tests: a temporary database and settings file, the
// simulated full-body suit at `timeScale` times real time (the tests wait on the samples' clock,
// so a faster suit shortens them without changing what is recorded) and the main window, shown
// and streaming.
#pragma once

#include "rehab/acquisition/simulated_suit.h"
#include "rehab/session/app_settings.h"
#include "rehab/session/session_controller.h"
#include "rehab/storage/database.h"
#include "rehab/ui/calibration_wizard.h"
#include "rehab/ui/main_window.h"
#include "test_widgets.h"

#include <QPushButton>
#include <QTemporaryDir>
#include <QTest>
#include <functional>
#include <gtest/gtest.h>
#include <memory>

namespace rehab::testing {

using rehab::test::child;

struct SimulatedWorkstation {
    QTemporaryDir dir;
    std::unique_ptr<storage::Database> database;
    std::unique_ptr<session::AppSettings> settings;
    std::unique_ptr<session::SessionController> controller;
    std::unique_ptr<ui::MainWindow> window;

    /// Opens everything; a gtest failure (and false) when something cannot be made.
    bool open(double timeScale) {
        if (!dir.isValid()) {
            ADD_FAILURE() << "no temporary folder";
            return false;
        }
        auto db = storage::Database::open(dir.filePath(QStringLiteral("workstation.sqlite")));
        if (!db) {
            ADD_FAILURE() << db.error().message;
            return false;
        }
        database = std::move(*db);
        settings =
            std::make_unique<session::AppSettings>(dir.filePath(QStringLiteral("settings.conf")));
        auto config = acquisition::SimulatedSuitConfig::fullBody();
        config.timeScale = timeScale;
        controller = std::make_unique<session::SessionController>(
            std::make_unique<acquisition::SimulatedSuit>(config), 1.75);
        window = std::make_unique<ui::MainWindow>(*controller, *database, *settings);
        window->show();
        if (!QTest::qWaitForWindowExposed(window.get())) {
            ADD_FAILURE() << "the window was not shown";
            return false;
        }
        controller->start();
        return true;
    }

    /// The window first: it uses the others.
    void close() {
        window.reset();
        controller.reset();
        database.reset();
    }
};

/// Clicks the calibration wizard's Start and waits for its end, pressing Repeat after a refused
/// step (up to twice, as a clinician would); `refused` runs before each Repeat. True when the
/// wizard finished.
inline bool runCalibrationWizard(ui::CalibrationWizard& wizard, int waitMs,
                                 const std::function<void()>& refused = {}) {
    QTest::mouseClick(child<QPushButton>(wizard, "wizardStart"), Qt::LeftButton);
    for (int repeats = 0; repeats < 3; ++repeats) {
        const bool ended = QTest::qWaitFor(
            [&] {
                return wizard.state() == ui::CalibrationWizard::StepState::Finished ||
                       wizard.state() == ui::CalibrationWizard::StepState::Failed;
            },
            waitMs);
        if (!ended) {
            ADD_FAILURE() << "step " << wizard.currentStep() << " did not finish";
            return false;
        }
        if (wizard.state() == ui::CalibrationWizard::StepState::Finished) {
            return true;
        }
        if (refused) {
            refused();
        }
        QTest::mouseClick(child<QPushButton>(wizard, "wizardRepeat"), Qt::LeftButton);
    }
    return wizard.state() == ui::CalibrationWizard::StepState::Finished;
}

} // namespace rehab::testing

// The workstation on Bluetooth, as a clinic would try it without hardware: the main window under
// Xvfb with a BleSource (Qt Bluetooth's real BlueZ backend) on a private bus where
// rehab-fake-bluez plays a full suit of 15 nodes. The Sensors dock lists every node streaming, a
// patient is created, a recording becomes a stored session, labelled simulated because the nodes
// say in their device info that they are (sensor type 0x7F).
#include "private_bus.h"
#include "rehab/acquisition/ble_source.h"
#include "rehab/session/session_controller.h"
#include "rehab/storage/database.h"
#include "rehab/ui/main_window.h"
#include "rehab/ui/node_panel.h"
#include "rehab/ui/node_status_model.h"
#include "rehab/ui/patient_dialog.h"
#include "rehab/ui/patients_page.h"
#include "test_widgets.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <gtest/gtest.h>

using namespace rehab;
using rehab::test::child;
using rehab::bluez_test::FakeBluez;
using rehab::bluez_test::PrivateBus;

namespace {
PrivateBus* g_bus = nullptr;
} // namespace

TEST(BluezWorkstation, ShowsTheSuitsNodesStreamingAndRecordsASession) {
    ASSERT_NE(g_bus, nullptr);
    ASSERT_TRUE(g_bus->isRunning()) << g_bus->error().toStdString();
    FakeBluez fake;
    ASSERT_TRUE(fake.start({QStringLiteral("--sensors"), QStringLiteral("15")}))
        << fake.error().toStdString();
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    auto db = storage::Database::open(dir.filePath(QStringLiteral("test.sqlite")));
    ASSERT_TRUE(db.has_value()) << db.error().message;
    // what the workstation's --source ble builds (app/workstation_main.cpp), with a short scan
    acquisition::BleSourceConfig config;
    config.nodes = acquisition::fullBodyNodeSetup();
    config.discoveryTimeoutMs = 3000;
    auto controller = std::make_unique<session::SessionController>(
        std::make_unique<acquisition::BleSource>(config), 1.75);
    auto window = std::make_unique<ui::MainWindow>(*controller, **db);
    window->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
    controller->start();

    // the Sensors dock: 15 rows, each node streaming
    ui::NodeStatusModel* model = child<ui::NodePanel>(window, "sensorsDock")->model();
    const QString streaming = acquisition::linkStateName(acquisition::NodeLinkState::Streaming);
    const auto allStreaming = [&] {
        if (model->rowCount() != 15) {
            return false;
        }
        for (int row = 0; row < 15; ++row) {
            if (model->index(row, ui::NodeStatusModel::LinkColumn).data().toString() != streaming) {
                return false;
            }
        }
        return true;
    };
    ASSERT_TRUE(QTest::qWaitFor(allStreaming, 30000)) << "rows: " << model->rowCount();
    // The 3D view draws on its own timer: on a loaded machine its first frame may come a little
    // after the last node reports streaming (seen once in a fresh clone's run).
    EXPECT_TRUE(QTest::qWaitFor([&] { return window->displayedFrameCount() > 0U; }, 10000));

    child<QAction>(window, "newPatientAction")->trigger();
    ui::PatientDialog* dialog = child<ui::PatientsPage>(window, "patientsPage")->patientDialog();
    ASSERT_NE(dialog, nullptr);
    child<QLineEdit>(dialog, "nameEdit")->setText(QStringLiteral("Ada Example"));
    child<QDoubleSpinBox>(dialog, "heightEdit")->setValue(168.0); // centimetres, the default unit
    child<QLineEdit>(dialog, "clinicIdEdit")->setText(QStringLiteral("P-0001"));
    dialog->accept();
    ASSERT_TRUE(child<QAction>(window, "recordAction")->isEnabled());
    child<QAction>(window, "recordAction")->trigger();
    ASSERT_TRUE(controller->isRecording());
    ASSERT_TRUE(QTest::qWaitFor([&] { return controller->recordingElapsedS() > 2.0; }, 10000));
    child<QAction>(window, "stopAction")->trigger();
    EXPECT_FALSE(controller->isRecording());

    QTableWidget* table = child<QTableWidget>(child<ui::PatientsPage>(window, "patientsPage"), "sessionTable");
    ASSERT_EQ(table->rowCount(), 1);
    EXPECT_EQ(table->item(0, ui::PatientsPage::DataColumn)->text(), QStringLiteral("Simulated"));
    const auto sessions = (*db)->sessions().ofPatient(*window->currentPatientId());
    ASSERT_TRUE(sessions.has_value());
    ASSERT_EQ(sessions->size(), 1U);
    EXPECT_TRUE(sessions->front().simulated);
    EXPECT_GE(sessions->front().durationS, 2.0);
    window.reset();
    controller.reset();
}

int main(int argc, char* argv[]) {
    ::testing::InitGoogleTest(&argc, argv);
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("RehabMotionTests"));
    QApplication::setApplicationName(QStringLiteral("RehabMotionTests"));
    if (::testing::GTEST_FLAG(list_tests)) {
        return RUN_ALL_TESTS();
    }
    PrivateBus bus;
    g_bus = &bus;
    const int result = RUN_ALL_TESTS();
    g_bus = nullptr;
    return result;
}

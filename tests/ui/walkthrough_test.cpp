// The user guide's walkthrough (docs/user-guide.md) at 1280x800 in English, German and Chinese, on
// the simulated suit: a new patient, the sensor preset, the calibration wizard, a pre-treatment
// session at 70 % reach and a post-treatment one at 90 %, Replay, Compare, the report preview and
// the export dialog. At every page and dialog the test looks for the defects of issue 20 that a
// widget tree shows: text cut off (a one-line label or a button narrower than its text, a table
// header narrower than its title, a chart label Qt Charts shortened to "..."), a window larger
// than the 1280x800 screen, and, in German, a number written with the English decimal point.
// With REHAB_WALKTHROUGH_DIR set, a screenshot of each stage (3D view included) goes there, for
// the eye.
#include "rehab/session/app_settings.h"
#include "rehab/session/session_controller.h"
#include "rehab/storage/database.h"
#include "rehab/ui/calibration_wizard.h"
#include "rehab/ui/capture_page.h"
#include "rehab/ui/comparison_page.h"
#include "rehab/ui/eliding_combo_box.h"
#include "rehab/ui/export_dialog.h"
#include "rehab/ui/main_window.h"
#include "rehab/ui/patient_dialog.h"
#include "rehab/ui/patients_page.h"
#include "rehab/ui/replay_page.h"
#include "rehab/ui/report_dialog.h"
#include "rehab/ui/sensor_setup_page.h"
#include "simulated_workstation.h"
#include "test_widgets.h"

#include <QAbstractButton>
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QGraphicsScene>
#include <QGraphicsTextItem>
#include <QHeaderView>
#include <QLabel>
#include <QLibraryInfo>
#include <QLineEdit>
#include <QLocale>
#include <QPointer>
#include <QPushButton>
#include <QRegularExpression>
#include <QScreen>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStyleOptionComboBox>
#include <QTabWidget>
#include <QTableView>
#include <QTableWidget>
#include <QTest>
#include <QTextDocument>
#include <QTranslator>
#include <QtCharts/QChartView>
#include <gtest/gtest.h>
#include <memory>

using namespace rehab;
using test::child;

namespace {

constexpr int kWalkWaitMs = 90000; // generous: a loaded 2-core machine, never a timed assertion

/// What a widget tree shows that a clinician would call a defect, one line per finding.
class DefectFinder {
public:
    explicit DefectFinder(QString language)
        : m_language(std::move(language)) {}

    void inspect(QWidget* root, const QString& stage) {
        QList<QWidget*> widgets = root->findChildren<QWidget*>();
        widgets.prepend(root);
        if (root->isWindow() && (root->width() > 1280 || root->height() > 800)) {
            add(stage, root,
                QStringLiteral("window %1x%2 does not fit 1280x800")
                    .arg(root->width())
                    .arg(root->height()));
        }
        for (QWidget* widget : widgets) {
            if (!widget->isVisible() || widget->width() <= 1) {
                continue;
            }
            if (auto* label = qobject_cast<QLabel*>(widget)) {
                inspectLabel(label, stage);
            } else if (auto* button = qobject_cast<QPushButton*>(widget)) {
                if (!button->text().isEmpty() &&
                    button->minimumSizeHint().width() > button->width() + 1) {
                    add(stage, button,
                        QStringLiteral("button \"%1\" cut (%2 px for %3)")
                            .arg(button->text())
                            .arg(button->width())
                            .arg(button->minimumSizeHint().width()));
                }
            } else if (auto* edit = qobject_cast<QLineEdit*>(widget)) {
                const int needed =
                    edit->fontMetrics().horizontalAdvance(edit->placeholderText()) + 12;
                if (edit->text().isEmpty() && !edit->placeholderText().isEmpty() &&
                    edit->width() < needed) {
                    add(stage, edit,
                        QStringLiteral("placeholder \"%1\" cut (%2 px for %3)")
                            .arg(edit->placeholderText())
                            .arg(edit->width())
                            .arg(needed));
                }
            } else if (auto* combo = qobject_cast<QComboBox*>(widget)) {
                inspectCombo(combo, stage);
            } else if (auto* view = qobject_cast<QTableView*>(widget)) {
                inspectHeader(view, stage);
                inspectCells(view, stage);
            } else if (auto* chart = qobject_cast<QChartView*>(widget)) {
                inspectChart(chart, stage);
            }
        }
    }

    const QStringList& defects() const { return m_defects; }

private:
    void add(const QString& stage, const QWidget* widget, const QString& what) {
        const QString name = widget->objectName().isEmpty()
                                 ? QString::fromLatin1(widget->metaObject()->className())
                                 : widget->objectName();
        const QString line = QStringLiteral("[%1 %2] %3: %4").arg(m_language, stage, name, what);
        if (!m_defects.contains(line)) {
            m_defects << line;
        }
    }

    /// German writes "86,2": a digit, a point, a digit is the English mark (dates are ISO, with
    /// hyphens; clock times use colons).
    void inspectNumber(const QString& text, const QString& stage, const QWidget* widget) {
        static const QRegularExpression englishDecimal(QStringLiteral("\\d\\.\\d"));
        if (m_language == QStringLiteral("de") && englishDecimal.match(text).hasMatch()) {
            add(stage, widget, QStringLiteral("English decimal point in \"%1\"").arg(text));
        }
        // A value rounded to "-0" (from -0.2) reads as a sign error.
        static const QRegularExpression negativeZero(QStringLiteral("(?<![\\d.,])-0(?![\\d.,])"));
        if (negativeZero.match(text).hasMatch()) {
            add(stage, widget, QStringLiteral("negative zero in \"%1\"").arg(text));
        }
    }

    /// A closed combo box shows its choice whole, or (an ElidingComboBox) ends it with "…";
    /// a QComboBox cuts a long one off mid-letter.
    void inspectCombo(QComboBox* combo, const QString& stage) {
        if (combo->currentText().isEmpty()) {
            return;
        }
        if (auto* eliding = qobject_cast<rehab::ui::ElidingComboBox*>(combo)) {
            const QString shown = eliding->shownText();
            if (shown != combo->currentText() && !shown.endsWith(QChar(0x2026))) {
                add(stage, combo, QStringLiteral("choice \"%1\" cut").arg(combo->currentText()));
            }
            return;
        }
        QStyleOptionComboBox option;
        option.initFrom(combo);
        option.editable = combo->isEditable();
        const QRect field = combo->style()->subControlRect(QStyle::CC_ComboBox, &option,
                                                           QStyle::SC_ComboBoxEditField, combo);
        const int needed = combo->fontMetrics().horizontalAdvance(combo->currentText());
        if (needed > field.width() + 1) {
            add(stage, combo,
                QStringLiteral("choice \"%1\" cut (%2 px for %3)")
                    .arg(combo->currentText())
                    .arg(field.width())
                    .arg(needed));
        }
    }

    void inspectLabel(QLabel* label, const QString& stage) {
        if (label->text().isEmpty() || !label->pixmap().isNull()) {
            return;
        }
        const bool rich = Qt::mightBeRichText(label->text()) || label->textFormat() == Qt::RichText;
        QString shown = label->text();
        if (label->buddy() != nullptr) {
            shown.remove(QRegularExpression(QStringLiteral("\\(&.\\)"))); // "纸张(&A)"
            shown.remove(QRegularExpression(QStringLiteral("&(?!&)")));   // "P&aper:"
        }
        if (rich) {
            QTextDocument document;
            document.setHtml(shown);
            shown = document.toPlainText();
        }
        inspectNumber(shown, stage, label);
        if (label->wordWrap() || shown.contains(QLatin1Char('\n'))) {
            return;
        }
        const int needed = label->fontMetrics().horizontalAdvance(shown);
        if (needed > label->contentsRect().width() + 1) {
            add(stage, label,
                QStringLiteral("label \"%1\" cut (%2 px for %3)")
                    .arg(shown)
                    .arg(label->contentsRect().width())
                    .arg(needed));
        }
    }

    void inspectHeader(QTableView* view, const QString& stage) {
        const QHeaderView* header = view->horizontalHeader();
        const QAbstractItemModel* model = view->model();
        if (!header->isVisible() || model == nullptr) {
            return;
        }
        for (int column = 0; column < model->columnCount(); ++column) {
            if (header->isSectionHidden(column)) {
                continue;
            }
            const QString title = model->headerData(column, Qt::Horizontal).toString();
            // The title's own width: a narrower section shortens it (an empty table's sections
            // are exactly as wide as their titles, and show them whole).
            const int needed = header->fontMetrics().horizontalAdvance(title);
            if (!title.isEmpty() && header->sectionSize(column) < needed) {
                add(stage, view,
                    QStringLiteral("header \"%1\" cut (%2 px for %3)")
                        .arg(title)
                        .arg(header->sectionSize(column))
                        .arg(needed));
            }
        }
    }

    void inspectCells(QTableView* view, const QString& stage) {
        const QAbstractItemModel* model = view->model();
        if (model == nullptr) {
            return;
        }
        const int rows = std::min(model->rowCount(), 40);
        for (int row = 0; row < rows; ++row) {
            for (int column = 0; column < model->columnCount(); ++column) {
                const QString text = model->index(row, column).data().toString();
                inspectNumber(text, stage, view);
                if (view->isColumnHidden(column) || text.isEmpty() ||
                    view->indexWidget(model->index(row, column)) != nullptr) {
                    continue;
                }
                // A cell wraps at spaces (word wrap) but never inside a word: a word wider than
                // its column is cut to "...". Cell margins: about 3 px either side.
                int widestWord = 0;
                for (const QString& word : text.split(QLatin1Char(' '), Qt::SkipEmptyParts)) {
                    widestWord = std::max(widestWord, view->fontMetrics().horizontalAdvance(word));
                }
                if (view->columnWidth(column) < widestWord + 6) {
                    add(stage, view,
                        QStringLiteral("cell \"%1\" cut (%2 px for %3)")
                            .arg(text)
                            .arg(view->columnWidth(column))
                            .arg(widestWord + 6));
                }
            }
        }
    }

    void inspectChart(QChartView* view, const QString& stage) {
        if (view->scene() == nullptr) {
            return;
        }
        for (const QGraphicsItem* item : view->scene()->items()) {
            const auto* text = dynamic_cast<const QGraphicsTextItem*>(item);
            if (text == nullptr || !text->isVisible()) {
                continue;
            }
            const QString plain = text->toPlainText();
            // Qt Charts shortens a label that it thinks does not fit to "..." (three dots).
            if (plain.endsWith(QStringLiteral("..."))) {
                add(stage, view, QStringLiteral("chart text cut to \"%1\"").arg(plain));
            }
            inspectNumber(plain, stage, view);
        }
    }

    QString m_language;
    QStringList m_defects;
};

class WalkthroughTest : public ::testing::TestWithParam<const char*> {
protected:
    void SetUp() override {
        const QString language = QString::fromLatin1(GetParam());
        QLocale::setDefault(QLocale(language));
        if (language != QStringLiteral("en")) {
            m_translator = std::make_unique<QTranslator>();
            ASSERT_TRUE(m_translator->load(QStringLiteral(REHAB_QM_DIR "/rehabmotion_") + language +
                                           QStringLiteral(".qm")));
            QCoreApplication::installTranslator(m_translator.get());
            m_qtTranslator = std::make_unique<QTranslator>();
            if (m_qtTranslator->load(QLocale(language), QStringLiteral("qtbase"),
                                     QStringLiteral("_"),
                                     QLibraryInfo::path(QLibraryInfo::TranslationsPath))) {
                QCoreApplication::installTranslator(m_qtTranslator.get());
            }
        }
        // The wizard and the recordings run on the samples' clock: 4x real time.
        ASSERT_TRUE(m_workstation.open(4.0));
        m_window = m_workstation.window.get();
        // As `rehabmotion --language` does: the settings file keeps its own language.
        m_window->context().setDisplayLanguage(language);
        m_window->resize(1280, 800);
        QCoreApplication::processEvents();
    }

    void TearDown() override {
        m_workstation.close();
        if (m_translator) {
            QCoreApplication::removeTranslator(m_translator.get());
        }
        if (m_qtTranslator) {
            QCoreApplication::removeTranslator(m_qtTranslator.get());
        }
        QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));
    }

    /// Inspects the window or a dialog (and saves its picture when asked to).
    void look(QWidget* widget, const QString& stage) {
        // Two event-loop turns: layouts and charts settle after a page is shown.
        QCoreApplication::processEvents();
        QTest::qWait(50);
        m_finder.inspect(widget, stage);
        const QString dir = qEnvironmentVariable("REHAB_WALKTHROUGH_DIR");
        if (dir.isEmpty()) {
            return;
        }
        const QString path =
            QStringLiteral("%1/%2-%3.png").arg(dir, QString::fromLatin1(GetParam()), stage);
        if (widget == m_window) {
            bool saved = false;
            m_window->saveScreenshot(path, [&saved](Result<void>) { saved = true; });
            EXPECT_TRUE(QTest::qWaitFor([&] { return saved; }, kWalkWaitMs));
        } else {
            widget->grab().save(path);
        }
    }

    bool waitSessionSeconds(double seconds) {
        session::SessionController* controller = m_workstation.controller.get();
        const double from = controller->currentSessionTimeS().value_or(0.0);
        return QTest::qWaitFor(
            [&] { return controller->currentSessionTimeS().value_or(0.0) >= from + seconds; },
            kWalkWaitMs);
    }

    void record(storage::SessionKind kind, int reachPercent, const QString& stage) {
        m_window->showPage(ui::WorkstationPage::Capture);
        ui::CapturePage* capture = child<ui::CapturePage>(m_window, "capturePage");
        child<QComboBox>(capture, "sessionKindCombo")
            ->setCurrentIndex(
                child<QComboBox>(capture, "sessionKindCombo")->findData(static_cast<int>(kind)));
        child<QSpinBox>(capture, "simulatedReachSpin")->setValue(reachPercent);
        QSignalSpy sessions(&m_window->context(), &ui::WorkstationContext::sessionsChanged);
        child<QAction>(m_window, "recordAction")->trigger();
        ASSERT_TRUE(waitSessionSeconds(4.0));
        capture->markerAction()->trigger();
        ASSERT_TRUE(waitSessionSeconds(4.0));
        look(m_window, stage);
        child<QAction>(m_window, "stopAction")->trigger();
        ASSERT_TRUE(sessions.count() > 0 || sessions.wait(kWalkWaitMs));
    }

    std::unique_ptr<QTranslator> m_translator;
    std::unique_ptr<QTranslator> m_qtTranslator;
    rehab::testing::SimulatedWorkstation m_workstation;
    ui::MainWindow* m_window = nullptr;
    DefectFinder m_finder{QString::fromLatin1(GetParam())};
};

} // namespace

TEST_P(WalkthroughTest, TheUserGuidesWalkthroughShowsNoCutTextNoOversizeWindowNoForeignDecimal) {
    ASSERT_EQ(m_window->width(), 1280);
    look(m_window, QStringLiteral("start"));

    // A new patient (File > New patient), with the height in centimetres.
    child<QAction>(m_window, "newPatientAction")->trigger();
    QPointer<ui::PatientDialog> dialog =
        child<ui::PatientsPage>(m_window, "patientsPage")->patientDialog();
    ASSERT_FALSE(dialog.isNull());
    QTest::keyClicks(child<QLineEdit>(dialog, "clinicIdEdit"), QStringLiteral("WALK-1"));
    QTest::keyClicks(child<QLineEdit>(dialog, "nameEdit"), QStringLiteral("Walk Through"));
    child<QDoubleSpinBox>(dialog, "heightEdit")->setValue(172.0);
    look(dialog, QStringLiteral("new-patient"));
    QTest::mouseClick(dialog->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok),
                      Qt::LeftButton);
    ASSERT_TRUE(
        QTest::qWaitFor([&] { return dialog.isNull() || !dialog->isVisible(); }, kWalkWaitMs));
    ASSERT_TRUE(m_window->currentPatientId().has_value());
    m_window->showPage(ui::WorkstationPage::Patients);
    look(m_window, QStringLiteral("patients"));

    // The Sensors page and the calibration wizard, one Start to the end (a refused step repeated).
    ui::SensorSetupPage* setup = child<ui::SensorSetupPage>(m_window, "sensorSetupPage");
    m_window->showPage(ui::WorkstationPage::Sensors);
    look(m_window, QStringLiteral("sensors"));
    child<QComboBox>(setup, "presetCombo")
        ->setCurrentIndex(child<QComboBox>(setup, "presetCombo")
                              ->findData(static_cast<int>(session::NodeSetupPreset::RightArm)));
    QTest::mouseClick(child<QPushButton>(setup, "presetButton"), Qt::LeftButton);
    QTest::mouseClick(child<QPushButton>(setup, "applySetupButton"), Qt::LeftButton);
    QTest::mouseClick(child<QPushButton>(setup, "calibrateButton"), Qt::LeftButton);
    ui::CalibrationWizard* wizard = setup->wizard();
    ASSERT_NE(wizard, nullptr);
    look(wizard, QStringLiteral("wizard-start"));
    ASSERT_TRUE(rehab::testing::runCalibrationWizard(
        *wizard, kWalkWaitMs, [&] { look(wizard, QStringLiteral("wizard-refused")); }));
    ASSERT_EQ(wizard->state(), ui::CalibrationWizard::StepState::Finished);
    look(wizard, QStringLiteral("wizard-done"));
    wizard->close();
    look(m_window, QStringLiteral("sensors-calibrated"));

    // Capture: before treatment at 70 % reach, after at 90 %.
    m_window->showPage(ui::WorkstationPage::Capture);
    look(m_window, QStringLiteral("capture"));
    // With View > Sensors open too, the window still fits the screen.
    auto* sensorsDock = m_window->findChild<QDockWidget*>(QStringLiteral("sensorsDock"));
    ASSERT_NE(sensorsDock, nullptr);
    sensorsDock->toggleViewAction()->trigger();
    ASSERT_TRUE(QTest::qWaitFor([&] { return sensorsDock->isVisible(); }, kWalkWaitMs));
    look(m_window, QStringLiteral("capture-with-sensors"));
    sensorsDock->toggleViewAction()->trigger();
    record(storage::SessionKind::PreTreatment, 70, QStringLiteral("recording-pre"));
    record(storage::SessionKind::PostTreatment, 90, QStringLiteral("recording-post"));

    // The patient's sessions with their largest ranges.
    m_window->showPage(ui::WorkstationPage::Patients);
    look(m_window, QStringLiteral("patients-sessions"));

    // Replay opens the newest session.
    m_window->showPage(ui::WorkstationPage::Replay);
    ASSERT_TRUE(QTest::qWaitFor(
        [&] { return child<ui::ReplayPage>(m_window, "replayPage")->durationS() > 0.0; },
        kWalkWaitMs));
    look(m_window, QStringLiteral("replay"));

    // Compare the latest pre/post pair, each of its tabs.
    m_window->showPage(ui::WorkstationPage::Compare);
    ui::ComparisonPage* compare = child<ui::ComparisonPage>(m_window, "comparisonPage");
    QTest::mouseClick(child<QPushButton>(compare, "latestPairButton"), Qt::LeftButton);
    ASSERT_GT(child<QTableWidget>(compare, "comparisonTable")->rowCount(), 0);
    auto* chartTabs = compare->findChild<QTabWidget*>();
    ASSERT_NE(chartTabs, nullptr);
    // The curves and the trend are read off the window's thread.
    ASSERT_TRUE(QTest::qWaitFor([&] { return !compare->readingCharts(); }, kWalkWaitMs));
    for (int tab = 0; tab < chartTabs->count(); ++tab) {
        chartTabs->setCurrentIndex(tab);
        look(m_window, QStringLiteral("compare-%1").arg(tab));
    }

    // The report preview of the comparison.
    m_window->exportReport();
    ui::ReportDialog* report = m_window->reportDialog();
    ASSERT_NE(report, nullptr);
    // The report's numbers in the window's language, as its words are (German "86,2").
    EXPECT_EQ(report->language(), QString::fromLatin1(GetParam()));
    look(report, QStringLiteral("report"));
    report->close();

    // The export dialog, from Compare: one of the two sessions compared, the other offered.
    auto* exportAction = m_window->findChild<QAction*>(QStringLiteral("exportSessionDataAction"));
    ASSERT_NE(exportAction, nullptr);
    ASSERT_TRUE(exportAction->isEnabled());
    exportAction->trigger();
    auto* exportDialog = m_window->findChild<ui::ExportDialog*>(QStringLiteral("exportDialog"));
    ASSERT_NE(exportDialog, nullptr);
    EXPECT_EQ(exportDialog->sessionId(), compare->comparison().afterSessionId);
    auto* exportSessions =
        exportDialog->findChild<QComboBox*>(QStringLiteral("exportSessionCombo"));
    ASSERT_NE(exportSessions, nullptr);
    EXPECT_EQ(exportSessions->count(), 2);
    auto* formats = exportDialog->findChild<QComboBox*>(QStringLiteral("exportFormatCombo"));
    ASSERT_NE(formats, nullptr);
    for (int format = 0; format < formats->count(); ++format) {
        formats->setCurrentIndex(format);
        look(exportDialog, QStringLiteral("export-%1").arg(format));
    }
    exportDialog->close();

    for (const QString& defect : m_finder.defects()) {
        ADD_FAILURE() << defect.toStdString();
    }
}

INSTANTIATE_TEST_SUITE_P(Languages, WalkthroughTest, ::testing::Values("en", "de", "zh_CN"),
                         [](const ::testing::TestParamInfo<const char*>& language) {
                             return std::string(language.param);
                         });

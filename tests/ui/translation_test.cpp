// Translations on screen. With the Simplified Chinese translation loaded (the .qm files the
// workstation embeds), the main window shows Chinese menus, tab titles and buttons; a dialog
// switches language at run time; and no visible string of the main workflows is left in English:
// every page's labels, buttons, tabs, headers, group boxes, combo items, placeholders, chart
// titles, menu and toolbar actions, and the dialogs opened from the window, are walked, and a
// text that equals an English source string of rehabmotion_zh_CN.ts (and is not itself a Chinese
// translation, such as "A4") counts as untranslated. Data (names, numbers) is never a source
// string.
#include "rehab/acquisition/simulated_suit.h"
#include "rehab/session/app_settings.h"
#include "rehab/session/session_controller.h"
#include "rehab/storage/database.h"
#include "rehab/ui/main_window.h"
#include "rehab/ui/settings_dialog.h"
#include "test_widgets.h"

#include <QAbstractButton>
#include <QAbstractItemView>
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDialog>
#include <QDockWidget>
#include <QFile>
#include <QGroupBox>
#include <QHeaderView>
#include <QLabel>
#include <QLibraryInfo>
#include <QLineEdit>
#include <QLocale>
#include <QMenu>
#include <QMenuBar>
#include <QRegularExpression>
#include <QSet>
#include <QTabBar>
#include <QTabWidget>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>
#include <QToolBar>
#include <QTranslator>
#include <QXmlStreamReader>
#include <QtCharts/QAbstractAxis>
#include <QtCharts/QAbstractSeries>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <algorithm>
#include <gtest/gtest.h>
#include <memory>

using namespace rehab;
using test::child;

namespace {

constexpr const char* kTsPath = REHAB_TRANSLATIONS_DIR "/rehabmotion_zh_CN.ts";

bool hasChinese(const QString& text) {
    return std::any_of(text.begin(), text.end(),
                       [](QChar c) { return c.unicode() >= 0x4E00 && c.unicode() <= 0x9FFF; });
}

QString withoutMnemonic(QString text) {
    // "&File" -> "File"; Chinese translations write the key as "(&F)".
    text.remove(QRegularExpression(QStringLiteral("\\(&.\\)")));
    text.replace(QStringLiteral("&&"), QStringLiteral("\x01"));
    text.remove(QLatin1Char('&'));
    text.replace(QStringLiteral("\x01"), QStringLiteral("&"));
    return text.trimmed();
}

/// The English source strings of the .ts file and the texts of their translations.
struct TsStrings {
    QSet<QString> sources;
    QSet<QString> translations;
};

TsStrings readTs(const QString& path) {
    TsStrings strings;
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return strings;
    QXmlStreamReader xml(&file);
    while (!xml.atEnd()) {
        if (xml.readNext() != QXmlStreamReader::StartElement)
            continue;
        if (xml.name() == QStringLiteral("source")) {
            strings.sources.insert(xml.readElementText());
        } else if (xml.name() == QStringLiteral("translation")) {
            // Plural forms are <numerusform> children; readElementText would drop them.
            const QString text = xml.readElementText(QXmlStreamReader::IncludeChildElements);
            if (!text.isEmpty())
                strings.translations.insert(text);
        } else if (xml.name() == QStringLiteral("numerusform")) {
            strings.translations.insert(xml.readElementText());
        }
    }
    return strings;
}

/// Collects the visible texts of a widget tree with where they were found.
class TextWalker {
public:
    void addText(const QString& text, const QString& where) {
        if (!text.trimmed().isEmpty())
            m_texts.emplace_back(text, where);
    }

    static QString nameOf(const QObject* object) {
        const QString name = object->objectName();
        return QString::fromLatin1(object->metaObject()->className()) +
               (name.isEmpty() ? QString() : QStringLiteral("#") + name);
    }

    void addActions(const QList<QAction*>& actions, const QString& where) {
        for (QAction* action : actions) {
            if (action->isSeparator() || !action->isVisible())
                continue;
            addText(action->text(), where + QStringLiteral(" > action"));
            if (QMenu* menu = action->menu()) {
                addText(menu->title(), where + QStringLiteral(" > menu"));
                addActions(menu->actions(), where + QStringLiteral(" > ") + menu->title());
            }
        }
    }

    void walk(QWidget* root) {
        addText(root->windowTitle(), nameOf(root) + QStringLiteral(" (title)"));
        QList<QWidget*> widgets = root->findChildren<QWidget*>();
        widgets.prepend(root);
        for (QWidget* widget : widgets) {
            if (!widget->isVisible())
                continue;
            const QString where = nameOf(widget);
            if (auto* label = qobject_cast<QLabel*>(widget)) {
                addText(label->text(), where);
            } else if (auto* button = qobject_cast<QAbstractButton*>(widget)) {
                addText(button->text(), where);
            } else if (auto* box = qobject_cast<QGroupBox*>(widget)) {
                addText(box->title(), where);
            } else if (auto* tabs = qobject_cast<QTabBar*>(widget)) {
                for (int i = 0; i < tabs->count(); ++i)
                    addText(tabs->tabText(i), where);
            } else if (auto* edit = qobject_cast<QLineEdit*>(widget)) {
                addText(edit->placeholderText(), where + QStringLiteral(" (placeholder)"));
            } else if (auto* combo = qobject_cast<QComboBox*>(widget)) {
                for (int i = 0; i < combo->count(); ++i)
                    addText(combo->itemText(i), where);
            } else if (auto* dock = qobject_cast<QDockWidget*>(widget)) {
                addText(dock->windowTitle(), where);
            } else if (auto* view = qobject_cast<QAbstractItemView*>(widget)) {
                walkModel(view, where);
            } else if (auto* chartView = qobject_cast<QChartView*>(widget)) {
                walkChart(chartView->chart(), where);
            } else if (auto* toolBar = qobject_cast<QToolBar*>(widget)) {
                addActions(toolBar->actions(), where);
            }
            if (auto* dock = qobject_cast<QDockWidget*>(widget))
                addText(dock->windowTitle(), where);
        }
    }

    const std::vector<std::pair<QString, QString>>& texts() const { return m_texts; }

private:
    void walkModel(QAbstractItemView* view, const QString& where) {
        const QAbstractItemModel* model = view->model();
        if (!model)
            return;
        const auto* table = qobject_cast<const QTableView*>(view);
        for (int column = 0; column < model->columnCount(); ++column) {
            if (!table || !table->horizontalHeader()->isSectionHidden(column)) {
                addText(model->headerData(column, Qt::Horizontal).toString(),
                        where + QStringLiteral(" (header)"));
            }
        }
        const int rows = std::min(model->rowCount(), 100);
        for (int row = 0; row < rows; ++row) {
            for (int column = 0; column < model->columnCount(); ++column) {
                addText(model->index(row, column).data().toString(),
                        where + QStringLiteral(" (cell)"));
            }
        }
    }

    void walkChart(QChart* chart, const QString& where) {
        if (!chart)
            return;
        addText(chart->title(), where + QStringLiteral(" (chart title)"));
        for (QAbstractAxis* axis : chart->axes())
            addText(axis->titleText(), where + QStringLiteral(" (axis)"));
        for (QAbstractSeries* series : chart->series())
            addText(series->name(), where + QStringLiteral(" (series)"));
    }

    std::vector<std::pair<QString, QString>> m_texts;
};

class ChineseWindowTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(m_dir.isValid());
        m_translator = std::make_unique<QTranslator>();
        ASSERT_TRUE(m_translator->load(QStringLiteral(REHAB_QM_DIR "/rehabmotion_zh_CN.qm")));
        ASSERT_TRUE(QCoreApplication::installTranslator(m_translator.get()));
        // Qt's own strings (standard dialog buttons), as the workstation loads them.
        m_qtTranslator = std::make_unique<QTranslator>();
        if (m_qtTranslator->load(QLocale(QStringLiteral("zh_CN")), QStringLiteral("qtbase"),
                                 QStringLiteral("_"),
                                 QLibraryInfo::path(QLibraryInfo::TranslationsPath))) {
            QCoreApplication::installTranslator(m_qtTranslator.get());
        }

        auto db = storage::Database::open(m_dir.filePath(QStringLiteral("test.sqlite")));
        ASSERT_TRUE(db.has_value()) << db.error().message;
        m_database = std::move(*db);
        // A patient with a stored session, so that the lists and tables show rows.
        storage::PatientRecord patient;
        patient.clinicId = QStringLiteral("P-0001");
        patient.displayName = QStringLiteral("Wang Fang");
        patient.heightM = 1.68;
        patient.affectedSide = storage::AffectedSide::Right;
        auto patientId = m_database->patients().add(patient);
        ASSERT_TRUE(patientId) << patientId.error().message;
        storage::SessionRecord session;
        session.patientId = *patientId;
        session.startedAtUtc = QDateTime::currentDateTimeUtc().addDays(-1);
        session.durationS = 30.0;
        session.kind = storage::SessionKind::PreTreatment;
        session.exercise = QStringLiteral("elbow_flexion");
        session.sourceDescription = QStringLiteral("simulated suit");
        session.simulated = true;
        session.sampleRateHz = 100.0;
        ASSERT_TRUE(m_database->sessions().add(session));

        m_settings =
            std::make_unique<session::AppSettings>(m_dir.filePath(QStringLiteral("settings.conf")));
        m_controller = std::make_unique<session::SessionController>(
            std::make_unique<acquisition::SimulatedSuit>(
                acquisition::SimulatedSuitConfig::fullBody()),
            1.75);
        m_window = std::make_unique<ui::MainWindow>(*m_controller, *m_database, *m_settings);
        m_window->show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(m_window.get()));
        m_controller->start();
        ASSERT_TRUE(m_window->selectPatient(*patientId));
    }

    void TearDown() override {
        m_window.reset();
        m_controller.reset();
        m_database.reset();
        QCoreApplication::removeTranslator(m_translator.get());
        QCoreApplication::removeTranslator(m_qtTranslator.get());
    }

    QTemporaryDir m_dir;
    std::unique_ptr<QTranslator> m_translator;
    std::unique_ptr<QTranslator> m_qtTranslator;
    std::unique_ptr<storage::Database> m_database;
    std::unique_ptr<session::AppSettings> m_settings;
    std::unique_ptr<session::SessionController> m_controller;
    std::unique_ptr<ui::MainWindow> m_window;
};

} // namespace

TEST_F(ChineseWindowTest, MenusTabsAndButtonsAreInChinese) {
    const QList<QAction*> menus = m_window->menuBar()->actions();
    ASSERT_FALSE(menus.isEmpty());
    for (const QAction* menu : menus)
        EXPECT_TRUE(hasChinese(menu->text())) << menu->text().toStdString();
    EXPECT_TRUE(hasChinese(child<QAction>(m_window, "settingsAction")->text()));
    EXPECT_TRUE(hasChinese(child<QAction>(m_window, "aboutAction")->text()));
    QTabWidget* pages = child<QTabWidget>(m_window, "pages");
    ASSERT_GT(pages->count(), 0);
    for (int i = 0; i < pages->count(); ++i)
        EXPECT_TRUE(hasChinese(pages->tabText(i))) << pages->tabText(i).toStdString();
    EXPECT_TRUE(hasChinese(child<QLabel>(m_window, "statusRecording")->text()));
    // Every page has at least one button, and its buttons speak Chinese.
    int chineseButtons = 0;
    for (int i = 0; i < pages->count(); ++i) {
        pages->setCurrentIndex(i);
        for (const QAbstractButton* button : pages->widget(i)->findChildren<QAbstractButton*>()) {
            if (button->isVisible() && hasChinese(button->text()))
                ++chineseButtons;
        }
    }
    EXPECT_GT(chineseButtons, 0);
}

TEST_F(ChineseWindowTest, ADialogSwitchesLanguageAtRunTime) {
    // Back to English, open the settings, then load Chinese while the dialog is open.
    QCoreApplication::removeTranslator(m_translator.get());
    m_window->openSettings();
    ui::SettingsDialog* dialog = m_window->settingsDialog();
    ASSERT_NE(dialog, nullptr);
    EXPECT_EQ(dialog->windowTitle(), QStringLiteral("Settings"));
    ASSERT_TRUE(QCoreApplication::installTranslator(m_translator.get()));
    QCoreApplication::processEvents(); // LanguageChange is posted to every widget
    EXPECT_TRUE(hasChinese(dialog->windowTitle())) << dialog->windowTitle().toStdString();
    EXPECT_TRUE(hasChinese(child<QTabWidget>(dialog, "settingsTabs")->tabText(0)));
}

TEST_F(ChineseWindowTest, NoVisibleStringOfTheMainWorkflowsIsUntranslated) {
    const TsStrings ts = readTs(QString::fromLatin1(kTsPath));
    ASSERT_GT(ts.sources.size(), 100) << kTsPath;
    QSet<QString> strippedSources;
    for (const QString& source : ts.sources)
        strippedSources.insert(withoutMnemonic(source));
    QSet<QString> strippedTranslations;
    for (const QString& translation : ts.translations)
        strippedTranslations.insert(withoutMnemonic(translation));

    TextWalker walker;
    walker.addActions(m_window->menuBar()->actions(), QStringLiteral("menu bar"));
    QTabWidget* pages = child<QTabWidget>(m_window, "pages");
    for (int i = 0; i < pages->count(); ++i) {
        pages->setCurrentIndex(i);
        QCoreApplication::processEvents();
        walker.walk(m_window.get());
    }
    // The dialogs the window opens, each non-modal.
    m_window->openSettings();
    m_window->showAbout();
    m_window->showKeyboardShortcuts();
    child<QAction>(m_window, "newPatientAction")->trigger();
    QCoreApplication::processEvents();
    for (QWidget* top : QApplication::topLevelWidgets()) {
        auto* dialog = qobject_cast<QDialog*>(top);
        if (!dialog || !dialog->isVisible())
            continue;
        if (auto* tabs = dialog->findChild<QTabWidget*>()) {
            for (int i = 0; i < tabs->count(); ++i) {
                tabs->setCurrentIndex(i);
                walker.walk(dialog);
            }
        } else {
            walker.walk(dialog);
        }
    }

    QStringList untranslated;
    QSet<QString> reported;
    for (const auto& [text, where] : walker.texts()) {
        const QString stripped = withoutMnemonic(text);
        const bool isSource = ts.sources.contains(text) || strippedSources.contains(stripped);
        const bool isTranslation =
            ts.translations.contains(text) || strippedTranslations.contains(stripped);
        if (isSource && !isTranslation && !reported.contains(text)) {
            reported.insert(text);
            untranslated << QStringLiteral("\"%1\" in %2").arg(text, where);
        }
    }
    EXPECT_TRUE(untranslated.isEmpty())
        << untranslated.size() << " visible strings are not translated into zh_CN:\n"
        << untranslated.join(QLatin1Char('\n')).toStdString();
    EXPECT_GT(walker.texts().size(), 50U); // the walk saw the window, not an empty shell
}

// rehab::Error in the user's language: errors made in the Qt-free core (a malformed raw CSV file)
// and in storage (a file that is not a database) shown under the workstation's German translator
// read as the German of translations/rehabmotion_de.ts, filled with the error's arguments; the
// codes are what a caller can branch on; an Error crosses threads in a queued errorOccurred.
// The expected German is read from the .ts file with an XML reader of its own, not through
// userMessage() or QTranslator.
#include "rehab/acquisition/simulated_suit.h"
#include "rehab/motion/raw_recording.h"
#include "rehab/session/user_message.h"
#include "rehab/storage/database.h"

#include <QCoreApplication>
#include <QFile>
#include <QTemporaryDir>
#include <QThread>
#include <QTranslator>
#include <QXmlStreamReader>
#include <gtest/gtest.h>
#include <map>
#include <memory>
#include <ostream>
#include <sstream>
#include <utility>

// Failures print the texts, not their UTF-16 code units.
void PrintTo(const QString& text, std::ostream* out) {
    *out << '"' << text.toStdString() << '"';
}

using namespace rehab;

namespace {

/// Every finished translation of the .ts file, by (context, source).
std::map<std::pair<QString, QString>, QString> readTsFile(const QString& path) {
    std::map<std::pair<QString, QString>, QString> entries;
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return entries;
    QXmlStreamReader xml(&file);
    QString context;
    QString source;
    while (!xml.atEnd()) {
        xml.readNext();
        if (!xml.isStartElement())
            continue;
        if (xml.name() == u"name")
            context = xml.readElementText();
        else if (xml.name() == u"source")
            source = xml.readElementText();
        else if (xml.name() == u"translation" &&
                 xml.attributes().value(QStringLiteral("type")) != u"unfinished")
            // Plural forms are <numerusform> children: read them too instead of stopping there.
            entries[{context, source}] =
                xml.readElementText(QXmlStreamReader::IncludeChildElements);
    }
    EXPECT_FALSE(xml.hasError()) << xml.errorString().toStdString();
    return entries;
}

/// QString::arg() filled in order, the way a translator's %1..%n are meant (each used once).
QString filled(QString text, const QStringList& args) {
    for (const QString& arg : args)
        text = text.arg(arg);
    return text;
}

class UserMessageTest : public ::testing::Test {
protected:
    void SetUp() override {
        m_german = readTsFile(QStringLiteral(REHAB_TRANSLATIONS_DIR "/rehabmotion_de.ts"));
        ASSERT_FALSE(m_german.empty());
        m_translator = std::make_unique<QTranslator>();
        ASSERT_TRUE(m_translator->load(QStringLiteral(REHAB_QM_DIR "/rehabmotion_de.qm")));
        QCoreApplication::installTranslator(m_translator.get());
    }
    void TearDown() override {
        if (m_translator)
            QCoreApplication::removeTranslator(m_translator.get());
    }

    /// The German of the .ts file; fails the test when the entry is missing.
    QString german(const char* context, const char* source) {
        const auto found = m_german.find({QString::fromUtf8(context), QString::fromUtf8(source)});
        EXPECT_NE(found, m_german.end()) << context << ": " << source;
        return found == m_german.end() ? QString() : found->second;
    }

    std::map<std::pair<QString, QString>, QString> m_german;
    std::unique_ptr<QTranslator> m_translator;
};

TEST_F(UserMessageTest, AMalformedRawCsvLineReadsInGermanWithItsLineAndValue) {
    std::istringstream csv("# rehabmotion-raw 1\n"
                           "# rate_hz 100\n"
                           "# node 1 segment pelvis\n"
                           "time_s,node,gyr_x,gyr_y,gyr_z,acc_x,acc_y,acc_z,mag_x,mag_y,mag_z\n"
                           "0.00,1,0,0,0,0,0,9.81,20,0,40\n"
                           "0.01,1,0,abc,0,0,0,9.81,20,0,40\n");
    const Result<motion::RawRecording> read = motion::readRawCsv(csv);
    ASSERT_FALSE(read.has_value());
    EXPECT_EQ(read.error().code, ErrorCode::InvalidInput);
    // The English for the command-line tool and the logs, unchanged by the translator.
    EXPECT_EQ(read.error().message,
              "Line 6: column gyr_y holds 'abc', which is not a finite number.");

    const QString inner = filled(german("rehab::motion", "column %1 holds %2, which is not a "
                                                         "finite number."),
                                 {QStringLiteral("gyr_y"), QStringLiteral("'abc'")});
    const QString expected =
        filled(german("rehab::motion", "Line %1: %2"), {QStringLiteral("6"), inner});
    EXPECT_EQ(session::userMessage(read.error()), expected);
    EXPECT_NE(session::userMessage(read.error()), QString::fromStdString(read.error().message));
}

TEST_F(UserMessageTest, AFileThatIsNotADatabaseIsRefusedInGermanWithItsPath) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString path = dir.filePath(QStringLiteral("notes.txt"));
    QFile file(path);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
    file.write("Termine: Montag 9 Uhr, Dienstag 14 Uhr\n");
    file.close();

    const auto opened = storage::Database::open(path);
    ASSERT_FALSE(opened.has_value());
    EXPECT_EQ(opened.error().code, ErrorCode::Database);
    const QString expected =
        filled(german("rehab::storage", "%1 is not a RehabMotion database (it is not an SQLite "
                                        "file). The file was not changed."),
               {path});
    EXPECT_EQ(session::userMessage(opened.error()), expected);
    EXPECT_TRUE(QFile::exists(path)); // refused, not replaced
}

TEST_F(UserMessageTest, AMissingFileIsNotFoundAndAnUnreadableOneIsIo) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const std::string missing = dir.filePath(QStringLiteral("missing.csv")).toStdString();
    const auto read = motion::readRawCsvFile(missing);
    ASSERT_FALSE(read.has_value());
    EXPECT_EQ(read.error().code, ErrorCode::NotFound);
    EXPECT_EQ(session::userMessage(read.error()),
              filled(german("rehab::motion", "Cannot open the raw recording '%1' for reading."),
                     {QString::fromStdString(missing)}));

    // A folder exists but cannot be read as a file: the caller is told to look at the file, not
    // to choose another name.
    const auto folder = motion::readRawCsvFile(dir.path().toStdString());
    ASSERT_FALSE(folder.has_value());
    EXPECT_NE(folder.error().code, ErrorCode::NotFound);
}

TEST_F(UserMessageTest, AnUntranslatableErrorShowsItsEnglishText) {
    const Error plain = fail("rehabmotion-cli: no such command").value();
    EXPECT_EQ(plain.code, ErrorCode::Unknown);
    EXPECT_EQ(session::userMessage(plain), QStringLiteral("rehabmotion-cli: no such command"));
}

TEST_F(UserMessageTest, AnArgumentHoldingAPlaceholderIsNotFilledAgain) {
    // A value "%2.csv" must not have its %2 replaced by the next argument, in English or German.
    const Error error =
        makeError(ErrorCode::InvalidInput,
                  REHAB_TR_NOOP("rehab::motion", "unknown segment %1 (known segments: %2)."),
                  "'%2.csv'", "pelvis");
    EXPECT_EQ(error.message, "unknown segment '%2.csv' (known segments: pelvis).");
    QString expected = german("rehab::motion", "unknown segment %1 (known segments: %2).");
    const qsizetype one = expected.indexOf(QStringLiteral("%1"));
    const qsizetype two = expected.indexOf(QStringLiteral("%2"));
    ASSERT_GE(one, 0);
    ASSERT_GE(two, 0);
    // The later placeholder first, so that the earlier one's position stays valid.
    if (two > one) {
        expected.replace(two, 2, QStringLiteral("pelvis"));
        expected.replace(one, 2, QStringLiteral("'%2.csv'"));
    } else {
        expected.replace(one, 2, QStringLiteral("'%2.csv'"));
        expected.replace(two, 2, QStringLiteral("pelvis"));
    }
    EXPECT_EQ(session::userMessage(error), expected);
}

TEST_F(UserMessageTest, ASourceErrorReachesAnotherThreadThroughAQueuedConnection) {
    acquisition::SimulatedSuit suit(acquisition::SimulatedSuitConfig::fullBody());
    QThread receiverThread;
    QObject receiver;
    receiver.moveToThread(&receiverThread);
    receiverThread.start();
    std::optional<Error> received;
    QObject::connect(
        &suit, &acquisition::SensorSource::errorOccurred, &receiver,
        [&received](const Error& error) { received = error; }, Qt::BlockingQueuedConnection);
    EXPECT_FALSE(suit.identifyNode(999, 5));
    receiverThread.quit();
    receiverThread.wait();
    ASSERT_TRUE(received.has_value());
    EXPECT_EQ(received->code, ErrorCode::NotFound);
    EXPECT_EQ(session::userMessage(*received), filled(german("rehab::acquisition::SimulatedSuit",
                                                             "The simulated suit has no node %1."),
                                                      {QStringLiteral("999")}));
}

} // namespace

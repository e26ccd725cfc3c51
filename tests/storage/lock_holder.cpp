// Helper of bad_files_test: another program holding a RehabMotion database locked. It opens the
// SQLite file given as its argument in exclusive locking mode, takes a write lock, prints "locked"
// and keeps the lock until its standard input is closed (or a line arrives).
#include <QCoreApplication>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QTextStream>
#include <cstdio>
#include <iostream>
#include <string>

int main(int argc, char* argv[]) {
    QCoreApplication app(argc, argv);
    if (argc != 2) {
        std::fprintf(stderr, "usage: storage_lock_holder FILE\n");
        return 2;
    }
    {
        QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), QStringLiteral("lock"));
        db.setDatabaseName(QString::fromLocal8Bit(argv[1]));
        if (!db.open()) {
            std::fprintf(stderr, "open: %s\n", db.lastError().text().toLocal8Bit().constData());
            return 1;
        }
        QSqlQuery q(db);
        // Exclusive locking mode keeps the lock after the write, so that no other connection can
        // read or write the file (also in WAL mode), as a second program or a copy tool would.
        for (const char* sql : {"PRAGMA locking_mode = EXCLUSIVE", "BEGIN EXCLUSIVE",
                                "CREATE TABLE IF NOT EXISTS lock_holder_probe (x)"}) {
            if (!q.exec(QString::fromLatin1(sql))) {
                std::fprintf(stderr, "%s: %s\n", sql, q.lastError().text().toLocal8Bit().constData());
                return 1;
            }
        }
        std::printf("locked\n");
        std::fflush(stdout);
        std::string line;
        std::getline(std::cin, line);
        // Leave the file as it was: the probe table is rolled back.
        q.exec(QStringLiteral("ROLLBACK"));
        q.finish();
        db.close();
    }
    QSqlDatabase::removeDatabase(QStringLiteral("lock"));
    return 0;
}

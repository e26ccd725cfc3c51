#!/usr/bin/env python3
# tests/storage/audit_chain_append.py FILE N: appends N entries to the audit log of the SQLite
# file FILE (a RehabMotion database with at least one entry), chained by the canonical form of
# docs/data-model.md ("Audit log") as written here, independently of the program, so that
# `rehabmotion-cli audit verify` can be checked and timed on a long log (docs/performance.md).
import hashlib, sqlite3, sys
n = int(sys.argv[2])
db = sqlite3.connect(sys.argv[1])
last_id, prev = db.execute('SELECT id, row_hash FROM audit_log ORDER BY id DESC LIMIT 1').fetchone()
def field(v):
    b = v.encode('utf-8')
    return b'\n' + str(len(b)).encode() + b':' + b
rows = []
for k in range(1, n + 1):
    rid = last_id + k
    at = '2026-12-21T11:%02d:%02d.%03dZ' % ((k // 60000) % 60, (k // 1000) % 60, k % 1000)
    who, act, pid, what = 'Dr. Bulk', 'view', '1', 'patient record'
    h = hashlib.sha256(prev.encode() + b'rehabmotion-audit-1' + field(str(rid)) + field(at) +
                       field(who) + field(act) + field(pid) + field(what)).hexdigest()
    rows.append((rid, at, who, act, 1, what, prev, h))
    prev = h
db.executemany('INSERT INTO audit_log (id, at_utc, clinician, action, patient_id, detail, '
               'prev_hash, row_hash) VALUES (?, ?, ?, ?, ?, ?, ?, ?)', rows)
db.commit()

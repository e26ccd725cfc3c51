#!/usr/bin/env bash
# Starts or stops a throw-away PostgreSQL server for the storage tests (a ctest fixture).
#   postgres_server.sh start <state-dir>   initdb + pg_ctl start on a temporary data folder, listening
#                                          only on a Unix socket in a temporary folder; writes
#                                          <state-dir>/connection (socket folder, port, user) and a
#                                          password file <state-dir>/pgpass (mode 0600) for PGPASSFILE
#   postgres_server.sh stop <state-dir>    pg_ctl stop, then removes the temporary folders
# It also listens on 127.0.0.1 with TLS (ssl = on, a certificate for "localhost" signed by a CA
# made for this run, <state-dir>/ca.crt; <state-dir>/other-ca.crt is a CA that signed nothing), so
# that sslmode=verify-full is tried for real (PostgresTlsTest). The port is drawn per start, as
# TCP ports, unlike socket folders, are shared with every other test run on the machine.
# The server requires a password (scram-sha-256) so that the tests prove the password comes from
# PGPASSFILE and never from RehabMotion's settings. initdb refuses to run as root: as root, the
# server runs as the `postgres` user, which owns the temporary folders.
set -euo pipefail

action=${1:?usage: postgres_server.sh start|stop <state-dir>}
state=${2:?usage: postgres_server.sh start|stop <state-dir>}
bin=${REHAB_POSTGRES_BIN:-/usr/lib/postgresql/15/bin}
port=$((20000 + RANDOM % 30000))
user=rehab_test

as_server_user() {
    if [ "$(id -u)" -eq 0 ]; then
        runuser -u postgres -- "$@"
    else
        "$@"
    fi
}

case "$action" in
start)
    if [ ! -x "$bin/initdb" ] || [ ! -x "$bin/pg_ctl" ]; then
        echo "postgres_server.sh: $bin/initdb or pg_ctl not found (Debian package postgresql)" >&2
        exit 1
    fi
    if [ -f "$state/connection" ]; then
        "$0" stop "$state" || true
    fi
    mkdir -p "$state"
    root=$(mktemp -d /tmp/rehab-pg.XXXXXX)
    mkdir "$root/data" "$root/socket"
    password=$(head -c 18 /dev/urandom | base64 | tr -dc 'A-Za-z0-9')
    printf '%s\n' "$password" > "$root/password"
    if [ "$(id -u)" -eq 0 ]; then
        chown -R postgres:postgres "$root"
    fi
    chmod 0700 "$root/data"
    as_server_user "$bin/initdb" -D "$root/data" -U "$user" --pwfile="$root/password" \
        --auth=scram-sha-256 --encoding=UTF8 --locale=C >"$root/initdb.log" 2>&1 || {
        echo "postgres_server.sh: initdb failed:" >&2
        cat "$root/initdb.log" >&2
        exit 1
    }
    rm -f "$root/password"
    # A CA for this run and the server's certificate for "localhost" (no IP address in it, so a
    # client asking for 127.0.0.1 with verify-full must refuse it).
    mkdir "$root/tls"
    (
        cd "$root/tls"
        openssl req -x509 -newkey rsa:2048 -nodes -days 2 -subj "/CN=RehabMotion test CA" \
            -keyout ca.key -out ca.crt
        openssl req -x509 -newkey rsa:2048 -nodes -days 2 -subj "/CN=RehabMotion other CA" \
            -keyout other-ca.key -out other-ca.crt
        openssl req -newkey rsa:2048 -nodes -subj "/CN=localhost" -keyout server.key \
            -out server.csr
        printf 'subjectAltName=DNS:localhost\n' > server.ext
        openssl x509 -req -in server.csr -CA ca.crt -CAkey ca.key -CAcreateserial -days 2 \
            -extfile server.ext -out server.crt
    ) >"$root/tls.log" 2>&1 || {
        echo "postgres_server.sh: could not make the test certificates (openssl):" >&2
        cat "$root/tls.log" >&2
        exit 1
    }
    chmod 0600 "$root/tls/server.key"
    if [ "$(id -u)" -eq 0 ]; then
        chown -R postgres:postgres "$root/tls"
    fi
    as_server_user "$bin/pg_ctl" -D "$root/data" -l "$root/server.log" -w -t 60 \
        -o "-c listen_addresses='127.0.0.1' -c unix_socket_directories='$root/socket' -p $port -c fsync=off -c ssl=on -c ssl_cert_file='$root/tls/server.crt' -c ssl_key_file='$root/tls/server.key'" \
        start >/dev/null || {
        echo "postgres_server.sh: the server did not start:" >&2
        cat "$root/server.log" >&2
        exit 1
    }
    umask 077
    {
        printf '%s:%s:*:%s:%s\n' "$root/socket" "$port" "$user" "$password"
        printf 'localhost:%s:*:%s:%s\n' "$port" "$user" "$password"
        printf '127.0.0.1:%s:*:%s:%s\n' "$port" "$user" "$password"
    } > "$state/pgpass"
    chmod 0600 "$state/pgpass"
    cp "$root/tls/ca.crt" "$state/ca.crt"
    cp "$root/tls/other-ca.crt" "$state/other-ca.crt"
    printf 'root=%s\nsocket=%s\nport=%s\nuser=%s\n' "$root" "$root/socket" "$port" "$user" \
        > "$state/connection"
    echo "PostgreSQL test server running on $root/socket and 127.0.0.1 (TLS), port $port"
    ;;
stop)
    if [ ! -f "$state/connection" ]; then
        exit 0
    fi
    root=$(sed -n 's/^root=//p' "$state/connection")
    status=0
    if [ -d "$root/data" ]; then
        as_server_user "$bin/pg_ctl" -D "$root/data" -m fast -w -t 60 stop >/dev/null || status=$?
    fi
    case "$root" in
    /tmp/rehab-pg.*) rm -rf "$root" ;;
    esac
    rm -f "$state/connection" "$state/pgpass" "$state/ca.crt" "$state/other-ca.crt"
    exit "$status"
    ;;
*)
    echo "usage: postgres_server.sh start|stop <state-dir>" >&2
    exit 2
    ;;
esac

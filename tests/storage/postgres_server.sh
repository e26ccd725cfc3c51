#!/usr/bin/env bash
# Starts or stops a throw-away PostgreSQL server for the storage tests (a ctest fixture).
#   postgres_server.sh start <state-dir>   initdb + pg_ctl start on a temporary data folder, listening
#                                          only on a Unix socket in a temporary folder; writes
#                                          <state-dir>/connection (socket folder, port, user) and a
#                                          password file <state-dir>/pgpass (mode 0600) for PGPASSFILE
#   postgres_server.sh stop <state-dir>    pg_ctl stop, then removes the temporary folders
# The server requires a password (scram-sha-256) so that the tests prove the password comes from
# PGPASSFILE and never from RehabMotion's settings. initdb refuses to run as root: as root, the
# server runs as the `postgres` user, which owns the temporary folders.
set -euo pipefail

action=${1:?usage: postgres_server.sh start|stop <state-dir>}
state=${2:?usage: postgres_server.sh start|stop <state-dir>}
bin=${REHAB_POSTGRES_BIN:-/usr/lib/postgresql/15/bin}
port=54329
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
    as_server_user "$bin/pg_ctl" -D "$root/data" -l "$root/server.log" -w -t 60 \
        -o "-c listen_addresses='' -c unix_socket_directories='$root/socket' -p $port -c fsync=off" \
        start >/dev/null || {
        echo "postgres_server.sh: the server did not start:" >&2
        cat "$root/server.log" >&2
        exit 1
    }
    umask 077
    printf '%s:%s:*:%s:%s\n' "$root/socket" "$port" "$user" "$password" > "$state/pgpass"
    chmod 0600 "$state/pgpass"
    printf 'root=%s\nsocket=%s\nport=%s\nuser=%s\n' "$root" "$root/socket" "$port" "$user" \
        > "$state/connection"
    echo "PostgreSQL test server running on $root/socket port $port"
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
    rm -f "$state/connection" "$state/pgpass"
    exit "$status"
    ;;
*)
    echo "usage: postgres_server.sh start|stop <state-dir>" >&2
    exit 2
    ;;
esac

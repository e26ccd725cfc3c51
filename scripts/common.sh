# Shared by scripts/run and scripts/test: the Debian packages RehabMotion needs, installed only when
# something is missing, so a second run costs a second, not a minute.
# shellcheck shell=bash

REHAB_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

REHAB_PACKAGES=(
    # toolchain
    cmake g++ make ninja-build
    # Qt 6: Widgets, Bluetooth, Charts (needs libqt6opengl6-dev), 3D, SQLite driver, translations
    qt6-base-dev libqt6opengl6-dev qt6-connectivity-dev qt6-charts-dev qt6-3d-dev
    qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools libqt6sql6-sqlite qt6-qpa-plugins
    # Qt's own strings (standard buttons, file dialogs) in Chinese and German
    qt6-translations-l10n
    # the motion core and the tests
    libeigen3-dev libexpected-dev libgtest-dev libgmock-dev libbenchmark-dev
    # a private D-Bus daemon for the Bluetooth tests against the BlueZ look-alike (tests/bluez)
    dbus
    # a virtual display with software OpenGL for the workstation and its UI tests
    xvfb xauth libgl1-mesa-dri libglx-mesa0 libegl-mesa0
    # fonts (Latin and CJK) and PDF tools for reports
    fonts-dejavu-core fonts-noto-cjk poppler-utils
    # the clinic database server (storage tests run against a real PostgreSQL) and its Qt driver;
    # openssl makes the test server's TLS certificates (sslmode=verify-full is tested)
    postgresql libqt6sql6-psql openssl
    # SQLite's own headers: the power-loss test's VFS in the libsqlite3 Qt's driver uses
    libsqlite3-dev
    # compressed recordings (BROAD trials are .csv.gz)
    zlib1g-dev
    # the protocol fuzzer (libFuzzer comes with clang)
    clang libclang-rt-14-dev
    # the window icon (Qt's SVG plugin), and the Debian package's checks (scripts/package-test)
    libqt6svg6 desktop-file-utils appstream
)

rehab_as_root() {
    if [ "$(id -u)" -eq 0 ]; then
        "$@"
    elif command -v sudo >/dev/null 2>&1; then
        sudo "$@"
    else
        echo "RehabMotion needs to install Debian packages, which needs root or sudo." >&2
        return 1
    fi
}

rehab_install_packages() {
    local missing=()
    local pkg
    for pkg in "${REHAB_PACKAGES[@]}" "$@"; do
        if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
            missing+=("$pkg")
        fi
    done
    if [ "${#missing[@]}" -eq 0 ]; then
        return 0
    fi
    echo "== Installing Debian packages: ${missing[*]}"
    rehab_as_root apt-get update -qq
    rehab_as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
        "${missing[@]}"
}

# rehab_build <preset> [targets...]: configure (once) and build with a CMake preset.
rehab_build() {
    local preset="$1"
    shift
    cmake --preset "$preset" -S "$REHAB_ROOT" >/dev/null
    if [ "$#" -gt 0 ]; then
        cmake --build --preset "$preset" --target "$@"
    else
        cmake --build --preset "$preset"
    fi
}

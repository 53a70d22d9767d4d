#!/bin/sh
# Starts the local PostgreSQL 15 cluster of the Debian `postgresql` package on loopback (if it
# is not running), makes sure the test role and database exist, and prints the connection
# settings for the storage tests as a shell assignment:
#   eval "$(tests/storage/start-postgres.sh)"   # sets and exports TURMELL_TEST_PG
# and TURMELL_TEST_PG_APP, the same for the application's least-privilege role.
# Idempotent. Needs root (or the postgres user) to start the cluster. Role, password and
# database may be overridden with TURMELL_PG_USER, TURMELL_PG_PASSWORD, TURMELL_PG_DB.
#
# TLS as a clinic server has it (docs/security.md, "The clinic server"): the script makes its
# own certificate authority and a server certificate for localhost and 127.0.0.1 with openssl
# (in TURMELL_PG_TLS_DIR, default /var/lib/postgresql/turmell-tls), starts the server with
# them, refuses the test role any connection without TLS (pg_hba.conf), and the printed
# settings connect with sslmode=verify-full against that authority. It also makes a second,
# unrelated authority, exported as TURMELL_TEST_PG_OTHER_CA, for the test that a server whose
# certificate the client cannot verify is refused.
set -eu

user="${TURMELL_PG_USER:-turmell}"
password="${TURMELL_PG_PASSWORD:-turmell}"
db="${TURMELL_PG_DB:-turmell_test}"
app_user="${TURMELL_PG_APP_USER:-turmell_app}"
app_password="${TURMELL_PG_APP_PASSWORD:-turmell_app}"
version="${TURMELL_PG_VERSION:-15}"
cluster="${TURMELL_PG_CLUSTER:-main}"

as_postgres() {
  if [ "$(id -un)" = postgres ]; then "$@"; else runuser -u postgres -- "$@"; fi
}

if ! command -v pg_ctlcluster >/dev/null 2>&1; then
  echo "start-postgres.sh: pg_ctlcluster not found (apt-get install postgresql)" >&2
  exit 1
fi
if ! pg_lsclusters -h | awk -v v="$version" -v c="$cluster" '$1 == v && $2 == c' | grep -q .; then
  echo "start-postgres.sh: creating cluster $version/$cluster" >&2
  pg_createcluster "$version" "$cluster" >&2
fi
if ! pg_lsclusters -h | awk -v v="$version" -v c="$cluster" '$1 == v && $2 == c && $4 == "online"' | grep -q .; then
  pg_ctlcluster "$version" "$cluster" start >&2
fi
port="$(pg_lsclusters -h | awk -v v="$version" -v c="$cluster" '$1 == v && $2 == c {print $3}')"

# Wait until the server accepts connections (at most 30 s).
i=0
until as_postgres psql -p "$port" -qtAc 'SELECT 1' >/dev/null 2>&1; do
  i=$((i + 1))
  if [ "$i" -gt 30 ]; then
    echo "start-postgres.sh: the server on port $port does not answer" >&2
    exit 1
  fi
  sleep 1
done

# The test role owns the test database and its tables (a clinic's administrator); the app role
# owns nothing and gets its privileges from `turmell-cli db grant` (docs/security.md).
ensure_role() { # ensure_role NAME PASSWORD
  if [ "$(as_postgres psql -p "$port" -qtAc "SELECT 1 FROM pg_roles WHERE rolname = '$1'")" != 1 ]; then
    as_postgres psql -p "$port" -qc "CREATE ROLE \"$1\" LOGIN PASSWORD '$2'" >&2
  else
    as_postgres psql -p "$port" -qc "ALTER ROLE \"$1\" LOGIN PASSWORD '$2'" >&2
  fi
}
ensure_role "$user" "$password"
ensure_role "$app_user" "$app_password"
if [ "$(as_postgres psql -p "$port" -qtAc "SELECT 1 FROM pg_database WHERE datname = '$db'")" != 1 ]; then
  as_postgres createdb -p "$port" -O "$user" "$db" >&2
fi

# The certificate authority and the server's certificate, made once and kept while they verify.
tls="${TURMELL_PG_TLS_DIR:-/var/lib/postgresql/turmell-tls}"
if ! command -v openssl >/dev/null 2>&1; then
  echo "start-postgres.sh: openssl not found (apt-get install openssl)" >&2
  exit 1
fi
make_ca() { # make_ca NAME: NAME.key, NAME.crt
  openssl req -x509 -newkey rsa:2048 -nodes -sha256 -days 3650 -subj "/CN=Turmell test $1" \
    -keyout "$tls/$1.key" -out "$tls/$1.crt" >/dev/null 2>&1
}
if ! [ -s "$tls/server.crt" ] || ! [ -s "$tls/other-ca.crt" ] ||
  ! openssl verify -CAfile "$tls/ca.crt" "$tls/server.crt" >/dev/null 2>&1; then
  echo "start-postgres.sh: making the test certificate authority and server certificate in $tls" >&2
  mkdir -p "$tls"
  chmod 0755 "$tls"
  make_ca ca
  make_ca other-ca
  openssl req -newkey rsa:2048 -nodes -sha256 -subj "/CN=localhost" \
    -keyout "$tls/server.key" -out "$tls/server.csr" >/dev/null 2>&1
  printf 'subjectAltName = DNS:localhost, IP:127.0.0.1, IP:::1\n' >"$tls/server.ext"
  openssl x509 -req -sha256 -days 3650 -in "$tls/server.csr" -CA "$tls/ca.crt" \
    -CAkey "$tls/ca.key" -CAcreateserial -extfile "$tls/server.ext" -out "$tls/server.crt" \
    >/dev/null 2>&1
  chmod 0644 "$tls/ca.crt" "$tls/other-ca.crt" "$tls/server.crt"
  chmod 0600 "$tls/ca.key" "$tls/other-ca.key" "$tls/server.key"
  if [ "$(id -un)" != postgres ]; then chown postgres: "$tls/server.key" "$tls/server.crt"; fi
fi
current_cert="$(as_postgres psql -p "$port" -qtAc 'SHOW ssl_cert_file')"
if [ "$current_cert" != "$tls/server.crt" ] || [ "$(as_postgres psql -p "$port" -qtAc 'SHOW ssl')" != on ]; then
  as_postgres psql -p "$port" -qc "ALTER SYSTEM SET ssl = on" >&2
  as_postgres psql -p "$port" -qc "ALTER SYSTEM SET ssl_cert_file = '$tls/server.crt'" >&2
  as_postgres psql -p "$port" -qc "ALTER SYSTEM SET ssl_key_file = '$tls/server.key'" >&2
  as_postgres psql -p "$port" -qtAc 'SELECT pg_reload_conf()' >/dev/null
fi
# No connection of the test role without TLS: the first matching pg_hba.conf line decides.
hba="$(as_postgres psql -p "$port" -qtAc 'SHOW hba_file')"
for role in "$user" "$app_user"; do
  if ! grep -q "^hostnossl all $role 127.0.0.1/32 reject" "$hba"; then
    tmp="$(mktemp)"
    {
      echo "# Turmell tests: role $role connects with TLS only (tests/storage/start-postgres.sh)"
      echo "hostnossl all $role 127.0.0.1/32 reject"
      echo "hostnossl all $role ::1/128 reject"
      cat "$hba"
    } >"$tmp"
    cat "$tmp" >"$hba"
    rm -f "$tmp"
    as_postgres psql -p "$port" -qtAc 'SELECT pg_reload_conf()' >/dev/null
  fi
done
# The reload is asynchronous: wait until a TLS connection is what the server gives.
i=0
settings="host=127.0.0.1 port=$port dbname=$db user=$user password=$password sslmode=verify-full sslrootcert=$tls/ca.crt"
until [ "$(psql "$settings" -qtAc 'SELECT ssl FROM pg_stat_ssl WHERE pid = pg_backend_pid()' 2>/dev/null)" = t ]; do
  i=$((i + 1))
  if [ "$i" -gt 30 ]; then
    echo "start-postgres.sh: the server on port $port does not take TLS connections" >&2
    exit 1
  fi
  sleep 1
done

echo "export TURMELL_TEST_PG='$settings'"
echo "export TURMELL_TEST_PG_OTHER_CA='$tls/other-ca.crt'"
echo "export TURMELL_TEST_PG_APP='host=127.0.0.1 port=$port dbname=$db user=$app_user password=$app_password sslmode=verify-full sslrootcert=$tls/ca.crt'"

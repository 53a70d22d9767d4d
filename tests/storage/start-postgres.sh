#!/bin/sh
# Starts the local PostgreSQL 15 cluster of the Debian `postgresql` package on loopback (if it
# is not running), makes sure the test role and database exist, and prints the connection
# settings for the storage tests as a shell assignment:
#   eval "$(tests/storage/start-postgres.sh)"   # sets and exports TURMELL_TEST_PG
# Idempotent. Needs root (or the postgres user) to start the cluster. Role, password and
# database may be overridden with TURMELL_PG_USER, TURMELL_PG_PASSWORD, TURMELL_PG_DB.
set -eu

user="${TURMELL_PG_USER:-turmell}"
password="${TURMELL_PG_PASSWORD:-turmell}"
db="${TURMELL_PG_DB:-turmell_test}"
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

if [ "$(as_postgres psql -p "$port" -qtAc "SELECT 1 FROM pg_roles WHERE rolname = '$user'")" != 1 ]; then
  as_postgres psql -p "$port" -qc "CREATE ROLE \"$user\" LOGIN PASSWORD '$password'" >&2
else
  as_postgres psql -p "$port" -qc "ALTER ROLE \"$user\" LOGIN PASSWORD '$password'" >&2
fi
if [ "$(as_postgres psql -p "$port" -qtAc "SELECT 1 FROM pg_database WHERE datname = '$db'")" != 1 ]; then
  as_postgres createdb -p "$port" -O "$user" "$db" >&2
fi

echo "export TURMELL_TEST_PG='host=127.0.0.1 port=$port dbname=$db user=$user password=$password'"

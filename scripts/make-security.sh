#!/usr/bin/env bash
# make-security.sh DIR N: the DDS-Security files of `swarm run --secure DIR` for agents 1..N
# (docs/SECURITY.md). Writes into DIR (created; must not exist or be empty):
#   ca.pem ca.key                      the CA: identity CA and permissions CA (ECDSA P-256, 10 years)
#   governance.xml governance.p7s      encrypt data, sign discovery, no unauthenticated participants
#   NAME.pem NAME.key                  one identity per process: plant, orchestrator, agent-1..agent-N
#   NAME.permissions.xml / .p7s        what NAME may publish and subscribe (signed by the CA)
# Agent K may publish only in partition <run>/agent-K (its error state, command, status); the bus
# drops a sample whose drone id is not its writer's (docs/SECURITY.md says why both are needed).
# Options (environment): SWARMSIM_SEC_DAYS (validity of identities and permissions, default 3650),
# SWARMSIM_SEC_NOT_AFTER / SWARMSIM_SEC_NOT_BEFORE (permissions validity, UTC "YYYY-MM-DDTHH:MM:SS").
set -euo pipefail

usage() { echo "usage: $0 DIR N   (N >= 1 agents, ids 1..N)" >&2; exit 2; }
[ $# -eq 2 ] || usage
dir=$1
n=$2
[[ "$n" =~ ^[0-9]+$ ]] && [ "$n" -ge 1 ] && [ "$n" -le 110 ] || { echo "make-security.sh: N: '$n' is not in 1..110" >&2; exit 2; }
if [ -e "$dir" ] && [ -n "$(ls -A "$dir" 2>/dev/null)" ]; then
  echo "make-security.sh: DIR: '$dir' exists and is not empty (files are never overwritten)" >&2
  exit 2
fi
command -v openssl >/dev/null || { echo "make-security.sh: openssl not found (scripts/install-deps.sh)" >&2; exit 1; }
days=${SWARMSIM_SEC_DAYS:-3650}
not_before=${SWARMSIM_SEC_NOT_BEFORE:-$(date -u -d '-1 day' +%Y-%m-%dT%H:%M:%S)}
not_after=${SWARMSIM_SEC_NOT_AFTER:-$(date -u -d "+$days days" +%Y-%m-%dT%H:%M:%S)}

# Everything is built in a scratch directory and moved into DIR at the end: no half-written DIR.
mkdir -p "$dir"
dir=$(cd "$dir" && pwd)
work=$(mktemp -d "$dir/.make-security.XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work"

subject() { echo "CN=$1,O=swarmsim"; }  # RFC 2253 order of -subj /O=swarmsim/CN=NAME

openssl ecparam -name prime256v1 -genkey -noout -out ca.key 2>/dev/null
openssl req -x509 -new -key ca.key -sha256 -days "$days" -subj "/O=swarmsim/CN=swarmsim CA" -out ca.pem 2>/dev/null

names=(plant orchestrator)
for ((k = 1; k <= n; k++)); do names+=("agent-$k"); done
serial=1
for name in "${names[@]}"; do
  openssl ecparam -name prime256v1 -genkey -noout -out "$name.key" 2>/dev/null
  openssl req -new -key "$name.key" -sha256 -subj "/O=swarmsim/CN=$name" -out "$name.csr" 2>/dev/null
  openssl x509 -req -in "$name.csr" -CA ca.pem -CAkey ca.key -set_serial "$serial" -sha256 -days "$days" \
    -out "$name.pem" 2>/dev/null
  rm "$name.csr"
  serial=$((serial + 1))
done

# Governance: every domain this project uses (1..230), every topic: read and write access control,
# discovery (builtin endpoints) signed, liveliness signed, user data encrypted (AES-GCM).
cat > governance.xml <<'EOF'
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains><id_range><min>1</min><max>230</max></id_range></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>SIGN</discovery_protection_kind>
      <liveliness_protection_kind>SIGN</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>NONE</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
EOF

# permissions NAME PUBLISHED_TOPICS...: NAME publishes those topics only in partition swarmsim.*/NAME
# (the bus's secure layout, bus.hpp), subscribes to every topic in every partition swarmsim.*/*.
permissions() {
  local name=$1
  shift
  {
    cat <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="$name">
      <subject_name>$(subject "$name")</subject_name>
      <validity><not_before>$not_before</not_before><not_after>$not_after</not_after></validity>
      <allow_rule>
        <domains><id_range><min>1</min><max>230</max></id_range></domains>
        <publish>
          <topics>
EOF
    for t in "$@"; do echo "            <topic>$t</topic>"; done
    cat <<EOF
          </topics>
          <partitions><partition>swarmsim.*/$name</partition></partitions>
        </publish>
        <subscribe>
          <topics><topic>*</topic></topics>
          <partitions><partition>swarmsim.*/*</partition></partitions>
        </subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
EOF
  } > "$name.permissions.xml"
}

permissions plant swarmsim_swarm_state swarmsim_tick_record swarmsim_status
permissions orchestrator swarmsim_run_control swarmsim_clock swarmsim_status
for ((k = 1; k <= n; k++)); do
  permissions "agent-$k" swarmsim_error_state swarmsim_command swarmsim_status
done

sign() { openssl smime -sign -in "$1" -text -out "$2" -signer ca.pem -inkey ca.key 2>/dev/null; }
sign governance.xml governance.p7s
for name in "${names[@]}"; do sign "$name.permissions.xml" "$name.permissions.p7s"; done

chmod 600 ./*.key
mv ./* "$dir"/
echo "make-security.sh: CA, governance and ${#names[@]} identities (plant, orchestrator, agent-1..agent-$n) in $dir"

#!/usr/bin/env bash
# DDS-Security material for tma-advisor (issue 20 item 4), made with Debian's openssl:
#
#   DIR/ca_cert.pem, ca_key.pem      one CA, both the identity CA and the permissions CA
#   DIR/governance.xml, .p7s         the domain's rules (.p7s: S/MIME-signed by the CA)
#   DIR/<role>/cert.pem, key.pem     the role's identity (EC prime256v1, signed by the CA)
#   DIR/<role>/permissions.xml, .p7s what the role may publish and subscribe (signed)
#
# for the roles service (tma-advisord), source (tma-plant, tma-replay) and display
# (tma-display). The programs read these names (src/adapters/dds/security.hpp):
# dds.security: {enabled: true, dir: DIR} in the service YAML (tma-display follows it), and
# --security DIR on tma-plant and tma-replay.
#
# Governance (every domain 0..232): unauthenticated participants may not join and join
# access control is on; discovery and liveliness are encrypted; tma/aircraft_states and
# tma/advisories are encrypted (data and metadata), every other topic signed; read and write
# access control on every topic. Permissions (default DENY):
#   service: publishes tma/advisories, tma/service_status; subscribes tma/aircraft_states,
#            tma/surveillance_frames
#   source:  publishes tma/aircraft_states, tma/surveillance_frames; subscribes
#            tma/advisories, tma/service_status
#   display: subscribes tma/advisories, tma/service_status, tma/aircraft_states
# A deployment that renames topics (dds.topics) must edit TOPIC_* below.
#
#   scripts/dds-security.sh                 # into out/dds-security (git-ignored)
#   scripts/dds-security.sh /tmp/sec        # elsewhere (made if missing)
#   CA_NAME="Other CA" scripts/dds-security.sh /tmp/other   # a second, unrelated CA
#
# Keys are written without a passphrase (mode 600): keep DIR private. Certificates and
# permissions are valid for 10 years from today.
set -euo pipefail

dir="${1:-out/dds-security}"
ca_name="${CA_NAME:-tma-advisor CA}"
TOPIC_STATES="${TOPIC_STATES:-tma/aircraft_states}"
TOPIC_FRAMES="${TOPIC_FRAMES:-tma/surveillance_frames}"
TOPIC_ADVISORIES="${TOPIC_ADVISORIES:-tma/advisories}"
TOPIC_STATUS="${TOPIC_STATUS:-tma/service_status}"
days=3650

command -v openssl >/dev/null || { echo "dds-security.sh: openssl not found (apt-get install openssl)" >&2; exit 2; }
mkdir -p "$dir"
umask 077

# The CA: self-signed, EC P-256 (what Fast DDS's PKI-DH accepts besides RSA-2048).
openssl ecparam -name prime256v1 -genkey -noout -out "$dir/ca_key.pem"
openssl req -x509 -new -sha256 -key "$dir/ca_key.pem" -days "$days" -subj "/O=tma-advisor/CN=$ca_name" \
  -addext "basicConstraints=critical,CA:TRUE" -addext "keyUsage=critical,keyCertSign,cRLSign,digitalSignature" \
  -out "$dir/ca_cert.pem"

sign() {  # sign IN OUT: S/MIME (text) with the permissions CA, as DDS-Security expects
  openssl smime -sign -text -in "$1" -out "$2" -signer "$dir/ca_cert.pem" -inkey "$dir/ca_key.pem"
}

topics() {  # topics NAME...: a <topics> element
  printf '          <topics>'
  for t in "$@"; do printf '<topic>%s</topic>' "$t"; done
  printf '</topics>\n'
}

cat > "$dir/governance.xml" <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<!-- tma-advisor's DDS-Security governance (scripts/dds-security.sh). Rules are taken in order:
     the first topic_rule whose expression matches a topic applies. -->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains><id_range><min>0</min><max>232</max></id_range></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
      <topic_access_rules>
$(for t in "$TOPIC_STATES" "$TOPIC_ADVISORIES"; do cat <<RULE
        <topic_rule>
          <topic_expression>$t</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
RULE
done)
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>SIGN</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
EOF
sign "$dir/governance.xml" "$dir/governance.p7s"

not_before="$(date -u +%Y-%m-%dT%H:%M:%S -d '-1 day')"
not_after="$(date -u +%Y-%m-%dT%H:%M:%S -d "+$days days")"

role() {  # role NAME "PUBLISHED..." "SUBSCRIBED..."
  local name="$1" pub="$2" sub="$3" d="$dir/$1"
  mkdir -p "$d"
  openssl ecparam -name prime256v1 -genkey -noout -out "$d/key.pem"
  openssl req -new -sha256 -key "$d/key.pem" -subj "/O=tma-advisor/CN=tma-$name" -out "$d/cert.csr"
  openssl x509 -req -sha256 -days "$days" -in "$d/cert.csr" -CA "$dir/ca_cert.pem" -CAkey "$dir/ca_key.pem" \
    -set_serial "0x$(openssl rand -hex 8)" -out "$d/cert.pem" 2>/dev/null
  rm -f "$d/cert.csr"
  # The subject exactly as Fast DDS compares it (RFC 2253).
  local subject
  subject="$(openssl x509 -in "$d/cert.pem" -noout -subject -nameopt RFC2253 | sed 's/^subject=//')"
  {
    echo '<?xml version="1.0" encoding="UTF-8"?>'
    echo "<!-- tma-advisor's DDS-Security permissions of the $name role (scripts/dds-security.sh). -->"
    echo '<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="omg_shared_ca_permissions.xsd">'
    echo '  <permissions>'
    echo "    <grant name=\"tma-$name\">"
    echo "      <subject_name>$subject</subject_name>"
    echo "      <validity><not_before>$not_before</not_before><not_after>$not_after</not_after></validity>"
    echo '      <allow_rule>'
    echo '        <domains><id_range><min>0</min><max>232</max></id_range></domains>'
    if [ -n "$pub" ]; then
      echo '        <publish>'
      # shellcheck disable=SC2086
      topics $pub
      echo '        </publish>'
    fi
    if [ -n "$sub" ]; then
      echo '        <subscribe>'
      # shellcheck disable=SC2086
      topics $sub
      echo '        </subscribe>'
    fi
    echo '      </allow_rule>'
    echo '      <default>DENY</default>'
    echo '    </grant>'
    echo '  </permissions>'
    echo '</dds>'
  } > "$d/permissions.xml"
  sign "$d/permissions.xml" "$d/permissions.p7s"
}

role service "$TOPIC_ADVISORIES $TOPIC_STATUS" "$TOPIC_STATES $TOPIC_FRAMES"
role source "$TOPIC_STATES $TOPIC_FRAMES" "$TOPIC_ADVISORIES $TOPIC_STATUS"
role display "" "$TOPIC_ADVISORIES $TOPIC_STATUS $TOPIC_STATES"

echo "dds-security.sh: CA '$ca_name', governance and the roles service, source, display in $dir"

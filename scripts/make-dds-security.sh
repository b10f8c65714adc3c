#!/usr/bin/env bash
# Generates a test PKI for DDS Security (Cyclone DDS builtin plugins) with openssl only.
#
#   scripts/make-dds-security.sh OUTDIR [--days N] [--expired] [--domain N|MIN-MAX] [--force]
#
# OUTDIR receives (all PEM; keys EC P-256, mode 0600; everything else 0644):
#   identity_ca.pem/.key        CA of the identities (authentication)
#   permissions_ca.pem/.key     CA that signs governance and permissions (access control)
#   governance.xml/.p7s         the domain rule: unauthenticated participants refused, join access
#                               control on, discovery, liveliness, RTPS messages, topic metadata
#                               and topic data protected with ENCRYPT, every topic ("*")
#   NAME_cert.pem, NAME_key.pem, NAME_permissions.xml/.p7s for each identity (each topic under both
#   namings: derail_status is rt/derail/status under ROS 2 names, and so on):
#     monitor     subscribes derail_track_input; publishes derail_status, derail_alert, derail_health
#     publisher   publishes derail_track_input only (the authorised input source, e.g. the HIL feeder)
#     readonly    subscribes derail_status, derail_alert, derail_health only (a display, a logger)
#     nowrite     authenticated, subscribes derail_track_input only: no write permission anywhere
#     tester      publishes derail_track_input, subscribes the outputs (a test bench: feeds the
#                 monitor and checks its answers, e.g. the latency benchmark)
#     expired     (--expired) like publisher, but its certificate expired yesterday
#     ros2_observer  a ROS 2 node (`ros2 topic echo`): subscribes the outputs under ROS 2 names, and
#                 the topics a ROS 2 node itself uses (ros_discovery_info, rt/rosout,
#                 rt/parameter_events, its parameter services rq/* and rr/*); publishes no derail topic
#   ros2_keystore/              an SROS2 keystore of the same CAs: public/ (the CA certificates),
#                               enclaves/governance.p7s, and enclaves/derail/observer/ with the
#                               files an SROS2 enclave holds (identity_ca.cert.pem, cert.pem,
#                               key.pem, permissions_ca.cert.pem, governance.p7s, permissions.p7s,
#                               permissions.xml): ROS_SECURITY_KEYSTORE=OUTDIR/ros2_keystore and
#                               --ros-args --enclave /derail/observer
#   Negative-test material signed by a CA nobody trusts (untrusted_ca.pem/.key):
#     untrusted_cert.pem/_key.pem   the publisher's subject name, issued by the untrusted CA
#                                   (used with the publisher's genuine signed permissions)
#     forged_permissions.xml/.p7s   nowrite's subject allowed to publish derail_track_input,
#     forged_governance.p7s         and the governance, signed by the untrusted CA
#   MANIFEST                    what each file is, the domain(s) and the validity
#
# The .p7s files are S/MIME signed (openssl smime -sign -text) by the permissions CA. Same
# arguments, same files, same subjects, serial numbers and validity (keys and signatures are
# fresh each run). Runs in about a second. Written whole or not at all: everything is made in a
# temporary directory beside OUTDIR and renamed into place at the end; an existing OUTDIR is
# refused unless --force (then replaced). Nothing here is for production keys: see
# docs/security.md for deploying with your own CA.
set -euo pipefail

usage() {
  echo "usage: $0 OUTDIR [--days N] [--expired] [--domain N|MIN-MAX] [--force]" >&2
  exit 2
}
die() {
  echo "make-dds-security: $*" >&2
  exit 1
}

out=""
days=365
expired=0
domain="0"
force=0
while (($# > 0)); do
  case "$1" in
    --days) [[ $# -ge 2 ]] || usage; days="$2"; shift 2 ;;
    --expired) expired=1; shift ;;
    --domain) [[ $# -ge 2 ]] || usage; domain="$2"; shift 2 ;;
    --force) force=1; shift ;;
    -h|--help) usage ;;
    -*) echo "make-dds-security: unknown option '$1'" >&2; usage ;;
    *) [[ -z "$out" ]] || usage; out="$1"; shift ;;
  esac
done
[[ -n "$out" ]] || usage
[[ "$days" =~ ^[0-9]+$ ]] && ((days >= 1 && days <= 36500)) || die "--days '$days': a whole number of days, 1..36500"
if [[ "$domain" =~ ^([0-9]+)-([0-9]+)$ ]]; then
  dmin=${BASH_REMATCH[1]}
  dmax=${BASH_REMATCH[2]}
elif [[ "$domain" =~ ^[0-9]+$ ]]; then
  dmin=$domain
  dmax=$domain
else
  die "--domain '$domain': a domain id (0..230) or a range MIN-MAX"
fi
((10#$dmin <= 10#$dmax && 10#$dmax <= 230)) || die "--domain '$domain': ids must be 0..230 and MIN <= MAX"
dmin=$((10#$dmin))
dmax=$((10#$dmax))
command -v openssl >/dev/null || die "openssl not found (Debian package openssl)"
out="${out%/}"
[[ -n "$out" ]] || die "OUTDIR must not be /"
if [[ -e "$out" && $force -eq 0 ]]; then
  die "'$out' exists; give --force to replace it"
fi
parent=$(dirname -- "$out")
[[ -d "$parent" ]] || die "parent directory '$parent' does not exist"
[[ -w "$parent" ]] || die "parent directory '$parent' is not writable"

umask 077
work=$(mktemp -d "$parent/.make-dds-security.XXXXXX") || die "cannot create a temporary directory in '$parent'"
old=""
cleanup() {
  rm -rf -- "$work"
  [[ -n "$old" && -d "$old" ]] && rm -rf -- "$old"
  return 0
}
trap cleanup EXIT
cd "$work"

# Errors from openssl are shown with the step that failed; its chatter otherwise is not.
run() {
  local what="$1"
  shift
  if ! "$@" >"$work/.log" 2>&1; then
    cat "$work/.log" >&2
    die "$what failed: $*"
  fi
}

# Times: one "now", truncated to the minute, so every date in one run agrees.
now_epoch=$(date -u +%s)
now_epoch=$((now_epoch - now_epoch % 60))
asn1() { date -u -d "@$1" +%Y%m%d%H%M%SZ; }  # GeneralizedTime for openssl ca
xsd() { date -u -d "@$1" +%Y-%m-%dT%H:%M:%S; }  # xs:dateTime for the permissions
day=86400
# Valid from an hour ago (clock skew between machines), for `days` days.
valid_from=$((now_epoch - 3600))
valid_to=$((now_epoch + days * day))
# The CAs start 30 days back so that an identity dated in the past still chains to a CA that
# was valid then (the expired identity below).
ca_from=$((now_epoch - 30 * day))
expired_from=$((now_epoch - 10 * day))
expired_to=$((now_epoch - day))

subject_base="/C=DE/O=derail test PKI"
# DN in the form the permissions' <subject_name> uses (RFC 4514 order: most specific first).
dn_of() { echo "CN=$1,O=derail test PKI,C=DE"; }

# ca.cnf reads the CA's database directory from CA_DIR (set per call below).
export CA_DIR="$work"
cat >ca.cnf <<'EOF'
[ ca ]
default_ca = derail_ca
[ derail_ca ]
database = $ENV::CA_DIR/index.txt
serial = $ENV::CA_DIR/serial
new_certs_dir = $ENV::CA_DIR
default_md = sha256
policy = policy_any
unique_subject = no
copy_extensions = none
email_in_dn = no
[ policy_any ]
countryName = optional
organizationName = optional
commonName = supplied
[ req ]
distinguished_name = req_dn
prompt = no
[ req_dn ]
CN = placeholder
[ v3_ca ]
basicConstraints = critical, CA:true, pathlen:0
keyUsage = critical, keyCertSign, cRLSign, digitalSignature
subjectKeyIdentifier = hash
[ v3_identity ]
basicConstraints = critical, CA:false
keyUsage = critical, digitalSignature, keyAgreement
subjectKeyIdentifier = hash
authorityKeyIdentifier = keyid
EOF

newkey() { run "key $1" openssl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:prime256v1 -out "$1"; }

# make_ca NAME CN SERIAL: a self-signed CA NAME.pem/NAME.key with its own database NAME.db/.
make_ca() {
  local name="$1" cn="$2" serial="$3"
  mkdir -p "$name.db"
  : >"$name.db/index.txt"
  printf '%s\n' "$serial" >"$name.db/serial"
  newkey "$name.key"
  run "CSR $name" openssl req -new -config ca.cnf -key "$name.key" -subj "$subject_base/CN=$cn" -out "$name.csr"
  CA_DIR="$work/$name.db" run "CA $name" openssl ca -batch -config ca.cnf -selfsign -notext \
    -keyfile "$name.key" -in "$name.csr" -out "$name.pem" -extensions v3_ca -preserveDN \
    -startdate "$(asn1 "$ca_from")" -enddate "$(asn1 "$valid_to")"
}

# make_identity CA FILE_PREFIX CN FROM TO: FILE_PREFIX_cert.pem/_key.pem issued by CA.
make_identity() {
  local ca="$1" prefix="$2" cn="$3" from="$4" to="$5"
  newkey "${prefix}_key.pem"
  run "CSR $prefix" openssl req -new -config ca.cnf -key "${prefix}_key.pem" -subj "$subject_base/CN=$cn" \
    -out "$prefix.csr"
  CA_DIR="$work/$ca.db" run "certificate $prefix" openssl ca -batch -config ca.cnf -notext \
    -cert "$ca.pem" -keyfile "$ca.key" -in "$prefix.csr" -out "${prefix}_cert.pem" -extensions v3_identity \
    -preserveDN -startdate "$(asn1 "$from")" -enddate "$(asn1 "$to")"
}

domains_xml() {
  if ((dmin == dmax)); then
    echo "<domains><id>$dmin</id></domains>"
  else
    echo "<domains><id_range><min>$dmin</min><max>$dmax</max></id_range></domains>"
  fi
}

topics_xml() {
  local t
  echo -n "<topics>"
  for t in "$@"; do echo -n "<topic>$t</topic>"; done
  echo -n "</topics>"
}

# permissions FILE GRANT CN PUBLISH_TOPICS SUBSCRIBE_TOPICS [NOT_BEFORE_EPOCH]
# (topics space-separated; "" for none).
permissions() {
  local file="$1" grant="$2" cn="$3" pub="$4" sub="$5" from="${6:-$valid_from}"
  {
    echo '<?xml version="1.0" encoding="UTF-8"?>'
    echo '<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">'
    echo '  <permissions>'
    echo "    <grant name=\"$grant\">"
    echo "      <subject_name>$(dn_of "$cn")</subject_name>"
    echo "      <validity><not_before>$(xsd "$from")</not_before><not_after>$(xsd "$valid_to")</not_after></validity>"
    echo '      <allow_rule>'
    echo "        $(domains_xml)"
    # Word splitting of the topic lists is intended; their patterns (rq/*) are not file names.
    set -f
    # shellcheck disable=SC2086
    [[ -n "$pub" ]] && echo "        <publish>$(topics_xml $pub)</publish>"
    # shellcheck disable=SC2086
    [[ -n "$sub" ]] && echo "        <subscribe>$(topics_xml $sub)</subscribe>"
    set +f
    echo '      </allow_rule>'
    echo '      <default>DENY</default>'
    echo '    </grant>'
    echo '  </permissions>'
    echo '</dds>'
  } >"$file"
}

# sign CA IN OUT: S/MIME (clear text) signature by CA, as the DDS Security builtin plugins read it.
sign() { run "signing $2" openssl smime -sign -text -in "$2" -out "$3" -signer "$1.pem" -inkey "$1.key"; }

outputs="derail_status derail_alert derail_health rt/derail/status rt/derail/alert rt/derail/health"
input="derail_track_input rt/derail/track_input"
# What a ROS 2 node publishes and subscribes of its own (rmw_cyclonedds): the graph, its log, the
# parameter events, and its parameter services' requests (subscribed) and replies (published).
ros2_node_pub="ros_discovery_info rt/rosout rt/parameter_events rr/*"
ros2_node_sub="ros_discovery_info rt/parameter_events rq/*"

make_ca identity_ca "derail identity CA" 1000
make_ca permissions_ca "derail permissions CA" 2000
make_ca untrusted_ca "derail untrusted CA" 9000

cat >governance.xml <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      $(domains_xml)
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>ENCRYPT</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
EOF
sign permissions_ca governance.xml governance.p7s

identities=(monitor publisher readonly nowrite tester ros2_observer)
declare -A cn=(
  [monitor]="derail monitor"
  [publisher]="derail input publisher"
  [readonly]="derail read-only client"
  [nowrite]="derail input recorder"
  [tester]="derail test bench"
  [expired]="derail expired publisher"
  [ros2_observer]="derail ROS 2 observer"
)
declare -A pub=([monitor]="$outputs" [publisher]="$input" [readonly]="" [nowrite]="" [tester]="$input" [expired]="$input"
  [ros2_observer]="$ros2_node_pub")
declare -A sub=([monitor]="$input" [publisher]="" [readonly]="$outputs" [nowrite]="$input" [tester]="$outputs" [expired]=""
  [ros2_observer]="rt/derail/status rt/derail/alert rt/derail/health $ros2_node_sub")
((expired)) && identities+=(expired)
for id in "${identities[@]}"; do
  if [[ "$id" == expired ]]; then
    # Only the certificate is out of date: its permissions are valid from its first day on
    # (a participant whose clock is in that window passes its own checks).
    make_identity identity_ca "$id" "${cn[$id]}" "$expired_from" "$expired_to"
    permissions "${id}_permissions.xml" "derail_$id" "${cn[$id]}" "${pub[$id]}" "${sub[$id]}" "$expired_from"
  else
    make_identity identity_ca "$id" "${cn[$id]}" "$valid_from" "$valid_to"
    permissions "${id}_permissions.xml" "derail_$id" "${cn[$id]}" "${pub[$id]}" "${sub[$id]}"
  fi
  sign permissions_ca "${id}_permissions.xml" "${id}_permissions.p7s"
done

# An impostor: the publisher's name from a CA nobody trusts (it presents the publisher's genuine
# permissions, which are public: they travel in the handshake).
make_identity untrusted_ca untrusted "${cn[publisher]}" "$valid_from" "$valid_to"
# Forged access control: nowrite's genuine identity with permissions that would let it publish
# the input, signed by the untrusted CA (with a governance signed by it too).
permissions forged_permissions.xml derail_forged "${cn[nowrite]}" "$input" ""
sign untrusted_ca forged_permissions.xml forged_permissions.p7s
sign untrusted_ca governance.xml forged_governance.p7s

# Every certificate chains as intended, and the expired one is expired (a check of this script).
for id in "${identities[@]}"; do
  if [[ "$id" == expired ]]; then
    if openssl verify -CAfile identity_ca.pem expired_cert.pem >/dev/null 2>&1; then
      die "expired_cert.pem verifies: it should have expired"
    fi
  else
    run "verifying ${id}_cert.pem" openssl verify -CAfile identity_ca.pem "${id}_cert.pem"
  fi
  run "verifying ${id}_permissions.p7s" openssl smime -verify -text -in "${id}_permissions.p7s" \
    -CAfile permissions_ca.pem -out /dev/null
done
run "verifying governance.p7s" openssl smime -verify -text -in governance.p7s -CAfile permissions_ca.pem -out /dev/null
if openssl verify -CAfile identity_ca.pem untrusted_cert.pem >/dev/null 2>&1; then
  die "untrusted_cert.pem verifies against identity_ca.pem"
fi

# The SROS2 keystore: the same CAs and governance, the observer's identity as enclave /derail/observer
# (copies, not links: the keystore may be copied to a ROS 2 machine as it is).
enclave=ros2_keystore/enclaves/derail/observer
mkdir -p ros2_keystore/public "$enclave"
cp identity_ca.pem ros2_keystore/public/identity_ca.cert.pem
cp permissions_ca.pem ros2_keystore/public/permissions_ca.cert.pem
cp governance.xml governance.p7s ros2_keystore/enclaves/
cp identity_ca.pem "$enclave/identity_ca.cert.pem"
cp permissions_ca.pem "$enclave/permissions_ca.cert.pem"
cp governance.p7s "$enclave/governance.p7s"
cp ros2_observer_cert.pem "$enclave/cert.pem"
cp ros2_observer_key.pem "$enclave/key.pem"
cp ros2_observer_permissions.xml "$enclave/permissions.xml"
cp ros2_observer_permissions.p7s "$enclave/permissions.p7s"

{
  echo "derail DDS Security test PKI (scripts/make-dds-security.sh), domains $dmin..$dmax"
  echo "generated $(date -u -d "@$now_epoch" +%Y-%m-%dT%H:%MZ); identities valid $(xsd "$valid_from")Z .. $(xsd "$valid_to")Z"
  echo "identity_ca.pem       identity CA (trust anchor for authentication)"
  echo "permissions_ca.pem    permissions CA (signs governance.p7s and *_permissions.p7s)"
  echo "governance.p7s        signed governance (source governance.xml)"
  for id in "${identities[@]}"; do
    printf '%-21s %s: publish [%s] subscribe [%s]\n' "${id}_cert.pem" "$(dn_of "${cn[$id]}")" "${pub[$id]}" "${sub[$id]}"
  done
  ((expired)) && echo "                      (expired_cert.pem valid $(xsd "$expired_from")Z .. $(xsd "$expired_to")Z only)"
  echo "untrusted_ca.pem      a CA nobody trusts"
  echo "untrusted_cert.pem    $(dn_of "${cn[publisher]}") issued by the untrusted CA"
  echo "forged_permissions.p7s  $(dn_of "${cn[nowrite]}") may publish $input, signed by the untrusted CA"
  echo "forged_governance.p7s   governance.xml signed by the untrusted CA"
  echo "ros2_keystore/        SROS2 keystore; enclave /derail/observer = ros2_observer's identity and permissions"
} >MANIFEST

rm -rf -- ./*.db ./*.csr ca.cnf .log
chmod 0644 -- *.pem *.xml *.p7s MANIFEST
chmod 0600 -- *.key *_key.pem
find ros2_keystore -type f -exec chmod 0644 {} +
chmod 0600 -- "$enclave/key.pem"
find ros2_keystore -type d -exec chmod 0755 {} +
chmod 0755 .

if [[ -e "$out" ]]; then
  old=$(mktemp -d "$parent/.make-dds-security-old.XXXXXX")
  mv -- "$out" "$old/"
fi
mv -- "$work" "$out"
work=/nonexistent-already-moved
echo "make-dds-security: wrote $out ($(ls "$out" | wc -l) files; domains $dmin..$dmax; valid $days days)"

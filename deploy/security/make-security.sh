#!/usr/bin/env bash
# Makes a DDS Security profile for a viewplan run (docs/reliability.md, "Security"):
#
#   OUT/ca/identity_ca.{pem,key}        the CA that signs every participant's identity
#   OUT/ca/permissions_ca.{pem,key}     the CA that signs governance and permissions
#   OUT/identities/<who>.{pem,key}      one identity per service, the supervisor, a viewer
#   OUT/governance.{xml,p7s}            every topic authenticated, access-controlled and
#                                       encrypted; unauthenticated participants refused
#   OUT/permissions.{xml,p7s}           what each identity may publish and subscribe to
#   OUT/cyclonedds/<who>.xml            Cyclone DDS configuration (CYCLONEDDS_URI)
#   OUT/fastdds/<who>.xml               Fast DDS profile (FASTRTPS_DEFAULT_PROFILES_FILE)
#   OUT/layout                          "one-host" or "network" (--layout)
#
# `viewplan run --security OUT` gives each process its own identity's files.
#
#   deploy/security/make-security.sh OUT [--layout one-host|network] [--path-in-config DIR]
#                                        [--ros-namespace NS] [--owner UID]
#
# --path-in-config: where OUT will be seen by the processes (a container's mount point;
# default: OUT itself). --ros-namespace: the ROS 2 namespace of the run (default /viewplan).
# --owner: give the files to that user, who must read the keys (the compose stack's
# containers run as uid 10001: deploy/docker-compose.secure.yml).
# --layout: one-host (the default; `viewplan run --security`) puts all of a Fast DDS
# participant's discovery on one receive thread: no multicast, one metatraffic unicast
# locator on 127.0.0.1, the first 32 participant ids there as initial peers; and makes
# Cyclone DDS listen on those ids' ports too (participant index auto, peer 127.0.0.1), so
# that the vendors find each other. With Fast DDS 2.9.1's multicast discovery, secure runs
# stalled in 31 of 40 tries (an authentication race fixed only in 2.9.2); in this layout,
# in none of 40 (docs/reliability.md). network: discovery as configured elsewhere
# (containers, several hosts): Cyclone DDS only, since Fast DDS 2.9.1 stalls there.
# Keys are EC P-256; the CAs' keys stay in OUT/ca: keep them there only for a test setup.
set -euo pipefail

usage() { sed -n '2,29p' "$0" | sed 's/^# \{0,1\}//'; }
[ $# -ge 1 ] || { usage >&2; exit 2; }
case "$1" in -h|--help) usage; exit 0 ;; esac
out=$1; shift
in_config="" ns="/viewplan" owner="" layout=one-host
while [ $# -gt 0 ]; do
  case "$1" in
    --path-in-config) in_config=$2; shift 2 ;;
    --ros-namespace) ns=$2; shift 2 ;;
    --owner) owner=$2; shift 2 ;;
    --layout) layout=$2; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    *) echo "make-security.sh: unknown argument '$1'" >&2; usage >&2; exit 2 ;;
  esac
done
case "$layout" in one-host|network) ;; *)
  echo "make-security.sh: --layout '$layout': want one-host or network" >&2; exit 2 ;;
esac
command -v openssl >/dev/null || { echo "make-security.sh: openssl is missing (apt-get install openssl)" >&2; exit 1; }
mkdir -p "$out"/{ca,identities,cyclonedds,fastdds}
out=$(cd "$out" && pwd)
[ -n "$in_config" ] || in_config=$out
rt="rt${ns%/}"  # ROS 2 topics of the namespace: rt/viewplan/...

# The Cyclone DDS security plugins (Debian: package libddsc0debian).
plugins=$(dirname "$(ls /usr/lib/*/libddsc0debian/libdds_security_auth.so \
  /usr/lib/libdds_security_auth.so /usr/local/lib/libdds_security_auth.so 2>/dev/null | head -1)" 2>/dev/null || true)
[ -n "$plugins" ] && [ "$plugins" != "." ] || plugins=/usr/lib/x86_64-linux-gnu/libddsc0debian

quiet() { "$@" >/dev/null 2>&1 || { echo "make-security.sh: failed: $*" >&2; "$@"; exit 1; }; }

# ------------------------------------------------------------------ certificate authorities
for ca in identity permissions; do
  if [ ! -f "$out/ca/${ca}_ca.pem" ]; then
    quiet openssl req -x509 -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes -sha256 \
      -days 3650 -subj "/O=viewplan/CN=viewplan ${ca} CA" \
      -keyout "$out/ca/${ca}_ca.key" -out "$out/ca/${ca}_ca.pem"
  fi
done

# ------------------------------------------------------------------ who may do what
# identity | topics it may publish | topics it may subscribe to (space-separated patterns;
# "@sl"/"@ot" after a topic: only in that partition, as the S3 estimates are).
# Every participant announces its ROS 2 node on ros_discovery_info (docs/ros2.md "Nodes");
# the recorder reads every ROS 2 topic for run.mcap (docs/ros2.md "Recording").
status="rt/viewplan/run/status" control="rt/viewplan/run/control" graph="ros_discovery_info"
rules=(
  "supervisor|$control $graph|$status"
  "world|$status $graph rt/viewplan/world/tick rt/viewplan/world/truth $rt/robot/true_pose $rt/markers/truth rt/clock|$control rt/viewplan/camera/wide/command rt/viewplan/camera/tele/command"
  "camera-wide|$status $graph rt/viewplan/camera/wide/measurement rt/tf rt/tf_static $rt/joint_states $rt/camera/wide/left/camera_info $rt/camera/wide/right/camera_info $rt/markers/camera/wide|$control rt/viewplan/camera/wide/command rt/viewplan/world/truth $rt/camera/wide/external_command"
  "camera-tele|$status $graph rt/viewplan/camera/tele/measurement rt/tf rt/tf_static $rt/joint_states $rt/camera/tele/left/camera_info $rt/camera/tele/right/camera_info $rt/markers/camera/tele|$control rt/viewplan/camera/tele/command rt/viewplan/world/truth $rt/camera/tele/external_command"
  "estimator|$status $graph rt/viewplan/estimate/coupled rt/viewplan/estimate/localization@sl rt/viewplan/estimate/tracker@ot $rt/robot/pose rt/tf $rt/markers/estimate|$control rt/viewplan/world/tick rt/viewplan/camera/wide/measurement rt/viewplan/camera/tele/measurement"
  "planner-sl|$status $graph rt/viewplan/camera/wide/command|$control rt/viewplan/estimate/localization@sl"
  "planner-ot|$status $graph rt/viewplan/camera/tele/command|$control rt/viewplan/estimate/tracker@ot"
  "planner-decide|$status $graph rt/viewplan/camera/wide/command rt/viewplan/camera/tele/command|$control rt/viewplan/estimate/coupled"
  "recorder|$status $graph|$control rt/viewplan/world/truth rt/viewplan/camera/wide/command rt/viewplan/camera/tele/command rt/viewplan/camera/wide/measurement rt/viewplan/camera/tele/measurement rt/viewplan/estimate/coupled rt/viewplan/estimate/localization@sl rt/viewplan/estimate/tracker@ot rt/tf rt/tf_static rt/clock $rt/*"
  # A ROS 2 viewer (RViz, a bag recorder): reads the standard topics and the graph, and
  # announces its own node, as every ROS 2 participant does.
  "viewer|$graph|rt/tf rt/tf_static rt/clock $rt/* $graph"
)

# <publish> or <subscribe> criteria for a list of patterns: one per partition.
criteria() {  # KIND PATTERNS...
  local kind=$1; shift
  local plain="" sl="" ot=""
  for topic in "$@"; do
    case "$topic" in
      *@sl) sl+="<topic>${topic%@sl}</topic>" ;;
      *@ot) ot+="<topic>${topic%@ot}</topic>" ;;
      *) plain+="<topic>$topic</topic>" ;;
    esac
  done
  [ -z "$plain" ] || echo "        <$kind><topics>$plain</topics></$kind>"
  [ -z "$sl" ] || echo "        <$kind><topics>$sl</topics><partitions><partition>sl</partition></partitions></$kind>"
  [ -z "$ot" ] || echo "        <$kind><topics>$ot</topics><partitions><partition>ot</partition></partitions></$kind>"
}

now=$(date -u +%Y-%m-%dT%H:%M:%S)
until=$(date -u -d "+10 years" +%Y-%m-%dT%H:%M:%S)
{
  echo '<?xml version="1.0" encoding="UTF-8"?>'
  echo '<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"'
  echo '     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">'
  echo '  <permissions>'
  for rule in "${rules[@]}"; do
    IFS='|' read -r who publish subscribe <<<"$rule"
    echo "    <grant name=\"$who\">"
    echo "      <subject_name>CN=$who,O=viewplan</subject_name>"
    echo "      <validity><not_before>$now</not_before><not_after>$until</not_after></validity>"
    echo "      <allow_rule>"
    echo "        <domains><id_range><min>0</min><max>230</max></id_range></domains>"
    # shellcheck disable=SC2086
    criteria publish $publish
    # shellcheck disable=SC2086
    criteria subscribe $subscribe
    echo "      </allow_rule>"
    echo "      <default>DENY</default>"
    echo "    </grant>"
  done
  echo '  </permissions>'
  echo '</dds>'
} >"$out/permissions.xml"

cat >"$out/governance.xml" <<'EOF'
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains><id_range><min>0</min><max>230</max></id_range></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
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

for document in governance permissions; do
  quiet openssl smime -sign -in "$out/$document.xml" -text -out "$out/$document.p7s" \
    -signer "$out/ca/permissions_ca.pem" -inkey "$out/ca/permissions_ca.key"
done

# The one-host layout's extra elements (--layout): Fast DDS's transport and discovery,
# Cyclone's discovery.
one_host_ids=32
fastdds_locator() { echo "<locator><udpv4><address>127.0.0.1</address></udpv4></locator>"; }
fastdds_transport_extra() {
  [ "$layout" = one-host ] && echo "<maxInitialPeersRange>$one_host_ids</maxInitialPeersRange>"
}
fastdds_discovery_extra() {
  [ "$layout" = one-host ] || return 0
  echo "        <metatrafficUnicastLocatorList>$(fastdds_locator)</metatrafficUnicastLocatorList>"
  echo "        <initialPeersList>$(fastdds_locator)</initialPeersList>"
}
cyclonedds_discovery() {
  [ "$layout" = one-host ] || return 0
  echo "    <Discovery>"
  echo "      <ParticipantIndex>auto</ParticipantIndex>"
  echo "      <MaxAutoParticipantIndex>$((one_host_ids - 1))</MaxAutoParticipantIndex>"
  echo "      <Peers><Peer address=\"127.0.0.1\"/></Peers>"
  echo "    </Discovery>"
}

# ------------------------------------------------------------------ identities and configs
for rule in "${rules[@]}"; do
  who=${rule%%|*}
  if [ ! -f "$out/identities/$who.pem" ]; then
    quiet openssl req -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes -sha256 \
      -subj "/O=viewplan/CN=$who" -keyout "$out/identities/$who.key" -out "$out/identities/$who.csr"
    quiet openssl x509 -req -in "$out/identities/$who.csr" -days 3650 -sha256 \
      -CA "$out/ca/identity_ca.pem" -CAkey "$out/ca/identity_ca.key" -CAcreateserial \
      -out "$out/identities/$who.pem"
    rm -f "$out/identities/$who.csr"
  fi
  d=$in_config
  cat >"$out/cyclonedds/$who.xml" <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<!-- DDS Security for '$who' (made by deploy/security/make-security.sh). -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
$(cyclonedds_discovery)
    <Security>
      <Authentication>
        <Library path="$plugins/libdds_security_auth.so" initFunction="init_authentication" finalizeFunction="finalize_authentication"/>
        <IdentityCA>file:$d/ca/identity_ca.pem</IdentityCA>
        <IdentityCertificate>file:$d/identities/$who.pem</IdentityCertificate>
        <PrivateKey>file:$d/identities/$who.key</PrivateKey>
      </Authentication>
      <AccessControl>
        <Library path="$plugins/libdds_security_ac.so" initFunction="init_access_control" finalizeFunction="finalize_access_control"/>
        <PermissionsCA>file:$d/ca/permissions_ca.pem</PermissionsCA>
        <Governance>file:$d/governance.p7s</Governance>
        <Permissions>file:$d/permissions.p7s</Permissions>
      </AccessControl>
      <Cryptographic>
        <Library path="$plugins/libdds_security_crypto.so" initFunction="init_crypto" finalizeFunction="finalize_crypto"/>
      </Cryptographic>
    </Security>
  </Domain>
</CycloneDDS>
EOF
  property() { echo "          <property><name>$1</name><value>$2</value></property>"; }
  {
    echo '<?xml version="1.0" encoding="UTF-8"?>'
    echo "<!-- DDS Security for '$who' (made by deploy/security/make-security.sh). -->"
    echo '<profiles xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">'
    # UDP only (containers do not share memory), and more initial announcements: a
    # handshake with a participant that has not discovered this one yet is lost.
    echo "  <transport_descriptors><transport_descriptor><transport_id>udp</transport_id><type>UDPv4</type>$(fastdds_transport_extra)</transport_descriptor></transport_descriptors>"
    echo '  <participant profile_name="viewplan_secure" is_default_profile="true">'
    echo '    <rtps>'
    echo '      <userTransports><transport_id>udp</transport_id></userTransports>'
    echo '      <useBuiltinTransports>false</useBuiltinTransports>'
    echo '      <builtin><discovery_config>'
    echo '        <initialAnnouncements><count>30</count><period><nanosec>200000000</nanosec></period></initialAnnouncements>'
    echo '      </discovery_config>'
    fastdds_discovery_extra
    echo '      </builtin>'
    echo '      <propertiesPolicy>'
    echo '        <properties>'
    property dds.sec.auth.plugin builtin.PKI-DH
    property dds.sec.auth.builtin.PKI-DH.identity_ca "file://$d/ca/identity_ca.pem"
    property dds.sec.auth.builtin.PKI-DH.identity_certificate "file://$d/identities/$who.pem"
    property dds.sec.auth.builtin.PKI-DH.private_key "file://$d/identities/$who.key"
    property dds.sec.access.plugin builtin.Access-Permissions
    property dds.sec.access.builtin.Access-Permissions.permissions_ca "file://$d/ca/permissions_ca.pem"
    property dds.sec.access.builtin.Access-Permissions.governance "file://$d/governance.p7s"
    property dds.sec.access.builtin.Access-Permissions.permissions "file://$d/permissions.p7s"
    property dds.sec.crypto.plugin builtin.AES-GCM-GMAC
    echo '        </properties>'
    echo '      </propertiesPolicy>'
    echo '    </rtps>'
    echo '  </participant>'
    echo '</profiles>'
  } >"$out/fastdds/$who.xml"
done
chmod 600 "$out"/identities/*.key "$out"/ca/*.key
[ -z "$owner" ] || chown -R "$owner" "$out"
echo "$layout" >"$out/layout"  # read by `viewplan run --security` (Fast DDS: one-host only)
echo "DDS Security profile in $out (${#rules[@]} identities, layout $layout; CAs in $out/ca)"

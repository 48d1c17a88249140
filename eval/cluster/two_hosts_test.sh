#!/usr/bin/env bash
# Shards on two hosts (issue 15): two test hosts made on this machine as network
# namespaces, each with its own sshd on a private address, reached over a veth pair; GNU
# parallel runs one shard on each through --sshlogin; the shards are merged and compared
# with the one-machine result. The hosts share this machine's file system (as cluster nodes
# share a network file system), so the shards write their folders where the merge reads
# them. Skips (exit 77, with the reason) without root, network namespaces, sshd or
# parallel; always removes its namespaces, links and sshd processes.
#   two_hosts_test.sh LINESEG WORK
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
skip() { echo "SKIP: $*"; exit 77; }
[ "$(id -u)" -eq 0 ] || skip "needs root to make network namespaces"
for tool in ip sshd ssh ssh-keygen parallel; do
  command -v "$tool" >/dev/null || skip "$tool is not installed (ci/install-deps)"
done
SSHD="$(command -v sshd)"

TAG="ls$$"                    # unique names: namespaces ${TAG}a/b, host links ${TAG}ha/hb
SUBNET_BASE=$(( ($$ % 200) + 20 ))
NAMESPACES=() LINKS=() SSHD_PIDFILES=() MADE_RUN_SSHD=0
cleanup() {
  set +e
  for f in "${SSHD_PIDFILES[@]}"; do [ -s "$f" ] && kill "$(cat "$f")" 2>/dev/null; done
  for l in "${LINKS[@]}"; do ip link del "$l" 2>/dev/null; done
  for n in "${NAMESPACES[@]}"; do ip netns del "$n" 2>/dev/null; done
  [ "$MADE_RUN_SSHD" -eq 1 ] && rmdir /run/sshd 2>/dev/null
  return 0
}
trap cleanup EXIT

ip netns add "${TAG}probe" 2>/dev/null || skip "cannot make a network namespace here (ip netns add failed)"
ip netns del "${TAG}probe"
if [ ! -d /run/sshd ]; then mkdir -p /run/sshd && MADE_RUN_SSHD=1; fi  # sshd's privilege separation dir

KEYS="$WORK/ssh"
mkdir -p "$KEYS"
chmod 700 "$KEYS"
ssh-keygen -q -t ed25519 -N "" -f "$KEYS/client" >/dev/null
ssh-keygen -q -t ed25519 -N "" -f "$KEYS/host" >/dev/null
cp "$KEYS/client.pub" "$KEYS/authorized_keys"

HOSTS=()
for k in a b; do
  ns="${TAG}$k" host_if="${TAG}h$k" ns_if="${TAG}n$k"
  octet=$([ "$k" = a ] && echo 1 || echo 2)
  net="10.${SUBNET_BASE}.${octet}"
  ip netns add "$ns" && NAMESPACES+=("$ns")
  ip link add "$host_if" type veth peer name "$ns_if" && LINKS+=("$host_if")
  ip link set "$ns_if" netns "$ns"
  ip addr add "$net.1/30" dev "$host_if"
  ip link set "$host_if" up
  ip netns exec "$ns" ip addr add "$net.2/30" dev "$ns_if"
  ip netns exec "$ns" ip link set "$ns_if" up
  ip netns exec "$ns" ip link set lo up
  cat > "$KEYS/sshd_$k.conf" <<CONF
ListenAddress $net.2
Port 22
HostKey $KEYS/host
AuthorizedKeysFile $KEYS/authorized_keys
PidFile $KEYS/sshd_$k.pid
PermitRootLogin prohibit-password
PasswordAuthentication no
KbdInteractiveAuthentication no
UsePAM no
StrictModes no
AcceptEnv CI
CONF
  SSHD_PIDFILES+=("$KEYS/sshd_$k.pid")
  ip netns exec "$ns" "$SSHD" -f "$KEYS/sshd_$k.conf" -E "$KEYS/sshd_$k.log" ||
    fail "sshd did not start in $ns: $(cat "$KEYS/sshd_$k.log")"
  HOSTS+=("root@$net.2")
done
SSH="ssh -i $KEYS/client -o BatchMode=yes -o StrictHostKeyChecking=no -o UserKnownHostsFile=/dev/null -o LogLevel=ERROR -o ConnectTimeout=5 -F /dev/null"
for h in "${HOSTS[@]}"; do
  for _ in $(seq 1 50); do $SSH "$h" true 2>/dev/null && break; sleep 0.1; done
  $SSH "$h" true || fail "cannot ssh to $h"
done
echo "test hosts: ${HOSTS[*]}"

one_machine
# One job slot per host, so the two shards run on the two hosts; each writes which host
# (its sshd's address, from SSH_CONNECTION) ran it.
parallel --will-cite --halt now,fail=1 --ssh "$SSH" --sshlogin "1/${HOSTS[0]},1/${HOSTS[1]}" \
  "echo \$SSH_CONNECTION > $WORK/host{}.txt && CI=1 $LINESEG ${EVAL_ARGS[*]} --shard {}/2 --out $WORK/shard{}" ::: 0 1
ran_on=$(for s in 0 1; do awk '{print $3}' "$WORK/host$s.txt"; done | sort -u | wc -l)
echo "shards ran on: $(awk '{print $3}' "$WORK"/host*.txt | tr '\n' ' ')"
[ "$ran_on" -eq 2 ] || fail "the two shards did not run on two hosts"
"$LINESEG" eval merge "$WORK/shard0" "$WORK/shard1" --out "$WORK/merged"
same "$WORK/one" "$WORK/merged"
echo "PASS"

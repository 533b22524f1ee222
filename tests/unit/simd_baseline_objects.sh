#!/bin/sh
# SPDX-License-Identifier: BSD-3-Clause
# Fails if an object of libsketch that is not a SIMD kernel translation unit holds an instruction
# beyond baseline x86-64 (SSE2): SSE3/SSSE3/SSE4.x, POPCNT/LZCNT, BMI, MOVBE, anything VEX
# or EVEX encoded (v-prefixed SIMD ops, ymm/zmm registers). Not tzcnt: GCC emits "rep bsf" for
# __builtin_ctz on baseline x86-64 (objdump shows tzcnt), which older CPUs run as bsf.
# Also fails if a kernel object and a baseline object define the same weak symbol (an inline
# function or template both instantiate): the linker keeps one copy, maybe the kernel's, which
# baseline code could then run before the CPU check.
# Usage: simd_baseline_objects.sh <kernel sources, comma separated> <object files...>
kernels=$1
shift
forbidden='(addsubp[sd]|hadd[sp][sd]|hsubp[sd]|movddup|movs[hl]dup|lddqu|pshufb|palignr|pabs[bwd]|phadd|phsub|pmaddubsw|pmulhrsw|psign[bwd]|blendv?p[sd]|pblend(w|vb)|dpp[sd]|extractps|insertps|pextr[bdq]|pinsr[bdq]|pmaxs[bd]|pmaxu[wd]|pmins[bd]|pminu[wd]|pmovsx|pmovzx|pmuldq|pmulld|ptest|round[ps][sd]|packusdw|pcmpeqq|pcmpgtq|mpsadbw|phminposuw|movntdqa|pcmp[ei]str[im]|crc32|popcnt|lzcnt|andn|bextr|blsi|blsmsk|blsr|bzhi|pdep|pext|rorx|sarx|shlx|shrx|movbe|v[a-z0-9]+)'
checked=0
failed=0
weak() { nm --defined-only "$1" | awk '$2 ~ /^[WVu]$/ && $3 !~ /^DW\.ref\./ { print $3 }'; }
kernel_weak=$(mktemp)
baseline_weak=$(mktemp)
trap 'rm -f "$kernel_weak" "$baseline_weak"' EXIT
for obj in "$@"; do
  skip=0
  old_ifs=$IFS
  IFS=','
  for k in $kernels; do
    case "$obj" in *"$k".o | *"$k".obj) skip=1 ;; esac
  done
  IFS=$old_ifs
  if [ "$skip" = 1 ]; then
    weak "$obj" >> "$kernel_weak"
    continue
  fi
  weak "$obj" >> "$baseline_weak"
  checked=$((checked + 1))
  bad=$(objdump -d --no-show-raw-insn "$obj" |
        awk -F'\t' 'NF >= 2 { print $2 }' |
        grep -E "^([a-z0-9]+ +)?$forbidden( |\$)|%[yz]mm" | sort | uniq -c | sort -rn | head -n 5)
  if [ -n "$bad" ]; then
    echo "FAIL: $obj (not a SIMD kernel) holds instructions beyond baseline x86-64:"
    echo "$bad"
    failed=1
  fi
done
sort -u -o "$kernel_weak" "$kernel_weak"
sort -u -o "$baseline_weak" "$baseline_weak"
shared=$(comm -12 "$kernel_weak" "$baseline_weak")
if [ -n "$shared" ]; then
  echo "FAIL: kernel and baseline objects both define (the linker keeps one copy):"
  echo "$shared" | head -n 10
  failed=1
fi
echo "checked $checked baseline objects (kernels: $kernels)"
[ "$checked" -gt 0 ] || { echo "FAIL: no objects checked"; exit 1; }
exit $failed

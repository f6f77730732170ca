#!/usr/bin/env bash
# check_readme_quote.sh EXAMPLE.cpp README.md
# Fails unless the first ```cpp block of README's "## C++ API" section is exactly the lines of
# EXAMPLE between "// [readme]" and "// [readme end]" (their common indentation removed).
set -euo pipefail
example=$1 readme=$2
want=$(awk '/\/\/ \[readme end\]/{exit} f{print} /\/\/ \[readme\]/{f=1; match($0,/^ */); n=RLENGTH}
  END{}' "$example" | awk -v n="$(grep -m1 '// \[readme\]' "$example" | sed 's|//.*||' | wc -c)" '{print substr($0, n)}')
have=$(awk '/^## C\+\+ API/{s=1; next} s && /^## /{exit} s && /^```cpp/{c=1; next} c && /^```/{exit} c{print}' "$readme")
if [[ -z "$want" ]]; then echo "$example has no // [readme] ... // [readme end] block" >&2; exit 1; fi
if [[ "$want" != "$have" ]]; then
  echo "README.md's C++ API block differs from $example (paste the example's block):" >&2
  diff <(echo "$have") <(echo "$want") >&2 || true
  exit 1
fi
echo "README quotes $example"

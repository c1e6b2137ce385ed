#!/bin/bash
# Full-duration label check: old balanced (N48, tol 1e-3, dt<=2e-3) vs candidates, early stop.
cd /tmp/labels
while pgrep -f "ladder-30.sh" > /dev/null; do sleep 5; done
for s in tg-grid-ca0.1-lambda1 tg-grid-ca0.1-lambda26.8 tg-grid-ca17-lambda1 tg-grid-ca17-lambda26.8 \
         tg-grid-ca80-lambda1 tg-grid-ca80-lambda26.8 tg-lambda1-ca17 tg-lambda10-ca17; do
  for c in "old|{ \"preset\": \"balanced\" }" "b1e-2|{ \"points\": 48, \"tolerance\": 1e-2, \"dt\": 1e-2, \"order\": 2, \"area_length_correction\": true }" "f1e-2|{ \"points\": 32, \"tolerance\": 1e-2, \"dt\": 1e-2, \"order\": 2, \"area_length_correction\": true }"; do
    name=${c%%|*}; res=${c#*|}
    python3 -c "
import json,sys
s=json.load(open('/work/wt-solver/sweeps/scenes/$s.json')); s['resolution']=json.loads('''$res'''); json.dump(s,open('$s-$name.json','w'))"
    st=$(date +%s.%N)
    /work/wt-solver/target/release/vesphase run $s-$name.json --out out-$s-$name --force > log-$s-$name.txt 2>&1
    echo "$s $name rc=$? wall=$(echo "$(date +%s.%N) - $st" | bc)" >> results.txt
  done
done
echo ALLDONE >> results.txt

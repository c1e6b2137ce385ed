#!/bin/bash
cd /tmp/labels
while pgrep -f "\./run.sh" > /dev/null; do sleep 3; done
for s in shear-lambda2-ca2 shear-lambda6-ca2 tg-grid-ca0.1-lambda1 tg-grid-ca0.1-lambda26.8 tg-grid-ca17-lambda1 tg-grid-ca17-lambda26.8 \
         tg-grid-ca80-lambda1 tg-grid-ca80-lambda26.8 tg-lambda1-ca17 tg-lambda10-ca17; do
  src=/work/wt-solver/sweeps/scenes/$s.json; [ -f $src ] || src=/tmp/labels/$s.json
  for c in "b5e-2|{ \"points\": 48, \"tolerance\": 5e-2, \"dt\": 1e-2, \"order\": 2, \"area_length_correction\": true }"; do
    name=${c%%|*}; res=${c#*|}
    python3 -c "
import json
s=json.load(open('$src')); s['resolution']=json.loads('''$res'''); json.dump(s,open('$s-$name.json','w'))"
    st=$(date +%s.%N)
    /work/wt-solver/target/release/vesphase run $s-$name.json --out out-$s-$name --force > log-$s-$name.txt 2>&1
    echo "$s $name rc=$? wall=$(echo "$(date +%s.%N) - $st" | bc)" >> results.txt
  done
done
echo ALLDONE3 >> results.txt

#!/bin/bash
cd /tmp/labels
while pgrep -f "labels/run.sh" > /dev/null; do sleep 3; done
python3 -c "
import json
s=json.load(open('/work/wt-solver/sweeps/scenes/shear-lambda2-ca2.json')); s['viscosity_ratio']=6; json.dump(s,open('/tmp/labels/shear-lambda6-ca2.json','w'))"
cp /work/wt-solver/sweeps/scenes/shear-lambda2-ca2.json /tmp/labels/shear-lambda2-ca2.json
for s in shear-lambda2-ca2 shear-lambda6-ca2; do
  for c in "old|{ \"preset\": \"balanced\" }" "b1e-2|{ \"points\": 48, \"tolerance\": 1e-2, \"dt\": 1e-2, \"order\": 2, \"area_length_correction\": true }" "f1e-2|{ \"points\": 32, \"tolerance\": 1e-2, \"dt\": 1e-2, \"order\": 2, \"area_length_correction\": true }"; do
    name=${c%%|*}; res=${c#*|}
    python3 -c "
import json
s=json.load(open('/tmp/labels/$s.json')); s['resolution']=json.loads('''$res'''); json.dump(s,open('$s-$name.json','w'))"
    st=$(date +%s.%N)
    /work/wt-solver/target/release/vesphase run $s-$name.json --out out-$s-$name --force > log-$s-$name.txt 2>&1
    echo "$s $name rc=$? wall=$(echo "$(date +%s.%N) - $st" | bc)" >> results.txt
  done
done
echo ALLDONE2 >> results.txt

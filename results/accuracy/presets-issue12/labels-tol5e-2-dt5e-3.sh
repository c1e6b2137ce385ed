#!/bin/bash
cd /tmp/labels
for s in shear-lambda2-ca2 shear-lambda6-ca2 tg-grid-ca0.1-lambda1 tg-grid-ca0.1-lambda26.8 tg-grid-ca17-lambda1 tg-grid-ca17-lambda26.8 \
         tg-grid-ca80-lambda1 tg-grid-ca80-lambda26.8 tg-lambda1-ca17 tg-lambda10-ca17; do
  src=/work/wt-solver/sweeps/scenes/$s.json; [ -f $src ] || src=/tmp/labels/$s.json
  name=b5e-3
  python3 -c "
import json
s=json.load(open('$src')); s['resolution']={'points':48,'tolerance':5e-2,'dt':5e-3,'order':2,'area_length_correction':True}; json.dump(s,open('$s-$name.json','w'))"
  /work/wt-solver/target/release/vesphase run $s-$name.json --out out-$s-$name --force > log-$s-$name.txt 2>&1
  echo "$s $name rc=$?" >> results4.txt
done
cd /tmp/sweep9
for f in ca80-l3.7276 ca80-l7.1969 ca80-l13.895 ca80-l26.827 ca80-l51.7947 ca80-l100 ca22.1567-l3.7276 ca22.1567-l100 ca6.1365-l3.7276; do
  python3 -c "
import json
s=json.load(open('$f.json')); s['resolution']={'points':48,'tolerance':5e-2,'dt':5e-3,'order':2,'area_length_correction':True}; json.dump(s,open('b5e-3-$f.json','w'))"
  /work/wt-solver/target/release/vesphase run b5e-3-$f.json --out b5e-3-out-$f --force > b5e-3-log-$f.txt 2>&1
  echo "$f rc=$?" >> /tmp/labels/results4.txt
done
echo ALLDONE >> /tmp/labels/results4.txt

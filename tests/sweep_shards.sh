#!/bin/sh
# sweep_shards.sh - a sweep cut into shards and joined again is the whole
# sweep, byte for byte: `evsim sweep --join`, the shards run by GNU parallel
# as docs/sweep.md runs them, its Slurm array script run task by task as
# Slurm runs it, and its sort; and shards given out of order, of another
# sweep, cut short or left out are refused, naming the file and line.
. "$EVSIM_SRCDIR/tests/tap.sh"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 1
deck="$EVSIM_SRCDIR/decks/testbed.deck"

# A small grid with a --vary axis whose values sort otherwise as text (50,
# 100, 150): 3 x 2 x 3 designs.
grid="--motor-kw 8:10:1 --battery-kg 300:350:50 --vary vehicle.payload_kg=50:150:50"
"$EVSIM" sweep $grid --no-history --csv whole.csv >/dev/null 2>err
[ $? -eq 0 ] && [ "$(wc -l <whole.csv)" -eq 19 ]
ok $? "the whole sweep runs: a header and 18 rows" "$(cat err)"

for k in 1 2 3 4; do
    "$EVSIM" sweep $grid --no-history --shard "$k/4" --csv "s$k.csv" >/dev/null 2>&1
done
"$EVSIM" sweep --join s1.csv s2.csv s3.csv s4.csv >joined.csv 2>err
rc=$?
[ $rc -eq 0 ] && cmp -s joined.csv whole.csv
ok $? "--join of the four shards is the whole sweep's table, byte for byte" "status $rc" \
    "$(cat err)" "$(diff joined.csv whole.csv | head -5)"

"$EVSIM" sweep --join s1.csv s2.csv s3.csv s4.csv --csv joined2.csv >out 2>err
[ $? -eq 0 ] && cmp -s joined2.csv whole.csv && [ ! -s out ]
ok $? "--join --csv FILE writes the table to the file alone" "$(cat err)"

# What cannot be the shards of one sweep, in their order.
bad "s1.csv:2: this design comes before the one it follows on the grid: give the shards in their order, 1 to 4" \
    sweep --join s2.csv s1.csv s3.csv s4.csv
bad "3 files hold 14 designs of a grid of 18: a shard is missing" \
    sweep --join s1.csv s2.csv s3.csv
# A row past the interleave's turn: shard 4 with one more than shard 3 has.
{ cat s4.csv; tail -n 1 whole.csv | sed 's/^10,/11,/'; } >more.csv
bad "more.csv:6: a row more than s3.csv has" sweep --join s1.csv s2.csv s3.csv more.csv
"$EVSIM" sweep --motor-kw 8:10:1 --battery-kg 300:350:50 --no-history --shard 2/4 \
    --csv other.csv >/dev/null 2>&1
bad "other.csv:1: its columns are not s1.csv's" sweep --join s1.csv other.csv s3.csv s4.csv
head -c 200 s3.csv >cut.csv
bad "cut.csv:[0-9]*: the line is cut short" sweep --join s1.csv s2.csv cut.csv s4.csv
bad "testbed.deck:1: not a sweep's CSV header" sweep --join "$deck"
bad "nothing.csv: cannot read: No such file or directory" sweep --join nothing.csv
bad "--join needs the shards' CSV files, shard 1 first" sweep --join
bad "unknown option '--motor-kw'" sweep --join --motor-kw 4:5:1 s1.csv

# A failed join leaves the file it was to write as it was.
echo "kept" >keep.csv
"$EVSIM" sweep --join s2.csv s1.csv s3.csv s4.csv --csv keep.csv >/dev/null 2>&1
[ $? -eq 2 ] && [ "$(cat keep.csv)" = "kept" ] && [ "$(ls | grep -c '^\.\?keep.csv.')" -eq 0 ]
ok $? "a refused join leaves --csv FILE as it was, and no temporary" "$(ls -a)"

# docs/sweep.md's commands, run here: GNU parallel's on the local cores (the
# options that send the jobs to other machines left out), on this grid.
doc="$EVSIM_SRCDIR/docs/sweep.md"
from_doc() { sed -n "$1" "$doc" | sed -n 's/^    //p'; }
on_grid() {
    sed -e "s|evsim sweep my.deck|\"$EVSIM\" sweep $deck|; s|evsim sweep testbed.deck|\"$EVSIM\" sweep $deck|" \
        -e "s|evsim |\"$EVSIM\" |g" \
        -e "s|--motor-kw 4:30:0.25 --battery-kg 200:700:5|$grid|" \
        -e 's/--sshloginfile nodes.txt --basefile [^ ]* --return sweep-{}.csv --cleanup//' \
        -e 's|{}/8|{}/4|; s/1 2 3 4 5 6 7 8$/1 2 3 4/; s/seq -f sweep-%g.csv 1 8/seq -f sweep-%g.csv 1 4/'
}
if command -v parallel >/dev/null 2>&1; then
    mkdir par
    from_doc '/^    parallel /,/^$/p' | on_grid >par/run.sh
    (cd par && sh ./run.sh) >par/out 2>&1
    rc=$?
    [ $rc -eq 0 ] && grep -q 'parallel' par/run.sh && grep -q -- '--join' par/run.sh \
        && [ "$(ls par/sweep-*.csv | wc -l)" -eq 4 ] && cmp -s par/sweep.csv whole.csv
    ok $? "docs/sweep.md's GNU parallel run in 4 shards, joined, is the whole sweep" \
        "status $rc" "$(cat par/run.sh)" "$(cat par/out)" \
        "$(diff par/sweep.csv whole.csv 2>&1 | head -5)"
else
    skip "docs/sweep.md's GNU parallel run in 4 shards, joined, is the whole sweep" \
        "GNU parallel is not installed (Debian: parallel)"
fi

# Its Slurm array script, each task as Slurm starts it (its environment),
# then the join job's command; on this grid and a 4-task array.
mkdir slurm
from_doc '/^    #!\/bin\/sh/,/^$/p' | on_grid >slurm/sweep.sbatch
grep -q '^#SBATCH --array=1-16$' slurm/sweep.sbatch && sh -n slurm/sweep.sbatch
ok $? "docs/sweep.md's Slurm script is a shell script with its array" "$(cat slurm/sweep.sbatch)"
# The same sweep whole: the script without its shard, to a file of its own.
sed -e 's|--shard "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT"||' \
    -e 's|--csv "sweep-$SLURM_ARRAY_TASK_ID.csv"|--csv whole.csv|' slurm/sweep.sbatch >slurm/whole.sh
(cd slurm && SLURM_CPUS_PER_TASK=2 sh ./whole.sh) >slurm/out 2>&1
for k in 1 2 3 4; do
    (cd slurm && SLURM_ARRAY_TASK_ID=$k SLURM_ARRAY_TASK_COUNT=4 SLURM_CPUS_PER_TASK=2 \
        sh ./sweep.sbatch) >>slurm/out 2>&1
done
from_doc "/^    sbatch --dependency/,/^\$/p" | sed -n "s/.*--wrap '\(.*\)'\$/\1/p" \
    | sed 's/1 16)/1 4)/' | on_grid >slurm/join.sh
(cd slurm && sh ./join.sh) >>slurm/out 2>&1
[ "$(ls slurm/sweep-*.csv | wc -l)" -eq 4 ] && [ -s slurm/whole.csv ] \
    && cmp -s slurm/sweep.csv slurm/whole.csv
ok $? "docs/sweep.md's Slurm array, task by task, and its join job give the whole sweep" \
    "$(cat slurm/join.sh)" "$(cat slurm/whole.sh)" "$(cat slurm/out)" \
    "$(diff slurm/sweep.csv slurm/whole.csv 2>&1 | head -5)"

# And the documented sort of the shards' rows, without evsim.
from_doc '/^    { head -n 1 sweep-1.csv/,/^$/p' >slurm/sort.sh
(cd slurm && rm -f sweep.csv && sh ./sort.sh)
grep -q 'sort' slurm/sort.sh && cmp -s slurm/sweep.csv slurm/whole.csv
ok $? "docs/sweep.md's sort of the shards' rows gives the whole sweep too" "$(cat slurm/sort.sh)"

done_testing

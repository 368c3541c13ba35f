#!/usr/bin/env bash
# Reproduces one shipped cascade from a fixed seed: generates the class's train set from the
# train worlds, trains the cascade, generates the test set from the test worlds (car_park,
# house, rubble; never seen in training) and scores it beside OpenCV's stock cascades for the
# same job. Usage (from the repository root, after a build):
#
#   training/models/reproduce.sh CLASS [WORK_DIR]
#
# CLASS: face_frontal, face_frontal_aug, face_left, face_right, face_lying, hand, chair or plant.
# Writes training/models/CLASS.xml and training/models/CLASS/ (the eval report); the data
# and the training run go to WORK_DIR (default data/models). Re-running resumes.
set -euo pipefail
cls=${1:?usage: reproduce.sh CLASS [WORK_DIR]}
work=${2:-data/models}
bin=${MJRESCUE:-build/apps/mjrescue}
export EGL_PLATFORM=${EGL_PLATFORM:-surfaceless}
stock=/usr/share/opencv4
# Per class: images per purpose in the train set, positives and negatives per stage,
# trainer options, and the stock cascades that do the same job. Every class's positives are
# cut from the train images as the detector sees them (the trainer's default with --data).
jitter="--jitter-copies 3 --jitter-shift 0.12 --jitter-scale 0.2 --mirror-positives"
# Profiles are not symmetric: jitter without mirroring, and CORE features (no 45-degree
# ones) so that `mjrescue cascade mirror` turns a left-profile cascade into a right one;
# body negatives and depth-2 trees.
profile="--mode CORE --jitter-copies 3 --jitter-shift 0.12 --jitter-scale 0.2 --negatives-from-positives --max-depth 2"
# Every class trains `stages` (20; hand 22, chair 28, plant 22); `ship` is the depth shipped, cut from that run
# (a run trained to fewer stages can differ: the acceptance floor depends on the stage count).
stages=20
ship=20
# Detect options for scoring (the defaults: scale factor 1.2, 3 neighbours, 20-pixel windows)
detect=""
tcls=$cls  # the class the cascade is trained as (face_right: face_left, then mirrored)
data=$cls  # the train set's folder under WORK_DIR (face_right trains on face_left's)
eclass=$cls  # the class it is scored as, on training/configs/${eclass}_test.yaml
# The robustness report beside the clean one (issue 13): ImageNet-C's ten benchmark
# corruptions at severities 1-5 (docs/corruptions.md); the frontal cascades on the whole test
# set (about 20 minutes; face_frontal's with the two held-out ones too), the others on 400 of
# its images, evenly spaced (about 7 for a face cascade on idle cores; chairs and plants, at
# scale factor 1.1, take longer).
robust="--no-roc --sheet 0 --corruptions benchmark --severities 1-5 --images 400"
mirror=0  # 1: the trained cascade is mirrored into the shipped one (face_right)
case "$cls" in
  # Negatives from the positive images too (victims' bodies) and depth-2 trees (stumps stall
  # at stage 17 on this train set's balls and round signs); 18 stages, chosen on the
  # validation set (training/configs/face_frontal_val.yaml) as the depth of highest recall
  # whose share of false detections there is at most 16 %.
  # Its robustness report: ImageNet-C's twelve that we have (the benchmark ten and the two
  # held out, speckle noise and Gaussian blur), the whole test set.
  face_frontal) count=4000 pos=4000 neg=4000 ship=18
    robust="--no-roc --sheet 0 --severities 1-5 --corruptions gaussian_noise,shot_noise,impulse_noise,speckle_noise,defocus_blur,motion_blur,gaussian_blur,jpeg,contrast,brightness,pixelate,fog"
    opts="--mode ALL $jitter --negatives-from-positives --max-depth 2"
    refs="$stock/haarcascades/haarcascade_frontalface_alt2.xml $stock/lbpcascades/lbpcascade_frontalface_improved.xml" ;;
  # Frontal faces trained with corruptions (issue 13): face_frontal's options on
  # face_frontal_aug_train.yaml, its train set with half the images corrupted by speckle
  # noise, Gaussian blur or depth haze (severity 1-4); 19 stages, chosen on the clean
  # validation set by face_frontal's rule, scored clean and under ImageNet-C's benchmark
  # corruptions (disjoint from the three; about 20 more minutes).
  face_frontal_aug) count=4000 pos=4000 neg=4000 ship=19 tcls=face_frontal eclass=face_frontal
    opts="--mode ALL $jitter --negatives-from-positives --max-depth 2" robust="${robust% --images 400}"
    refs="training/models/face_frontal.xml" ;;
  # Left profiles: the profile options; 18 stages, chosen on
  # training/configs/face_left_val.yaml as for frontal faces.
  face_left) count=2000 pos=4000 neg=4000 ship=18 opts="$profile"
    refs="$stock/haarcascades/haarcascade_profileface.xml $stock/haarcascades/haarcascade_profileface.xml:mirror" ;;
  # Right profiles: one left-profile cascade trained on the left train set and the right
  # train set mirrored (--mirrored-data: twice the distinct victims), the profile options;
  # 18 stages cut from its 20, chosen on face_right_val.yaml (mirrored) as for frontal
  # faces, then mirrored into a right-profile cascade.
  face_right) count=2000 pos=4000 neg=4000 ship=18 tcls=face_left data=face_left mirror=1
    opts="--mirrored-data $work/face_right_train --mirrored-class face_right $profile"
    refs="$stock/haarcascades/haarcascade_profileface.xml:mirror $stock/haarcascades/haarcascade_profileface.xml" ;;
  # Lying heads whose face shows (the config's yaw bin: lying on the back or the side, not
  # the back of the head): body negatives and cameras up to 1.6 m as for the upright faces,
  # depth-2 trees (stumps stall after 14 stages), a train set of 3000 positive images at
  # four a scene (1526 distinct lying faces).
  face_lying) count=3000 pos=4000 neg=4000
    opts="--mode ALL $jitter --negatives-from-positives --max-depth 2" refs="" ;;
  # Hands: depth-2 trees, body negatives, and part negatives (windows on the hand whose IoU
  # with its box is below 0.4: the forearm it ends); 22 stages, the depth of highest AP50 on
  # the validation set (training/configs/hand_val.yaml).
  hand) count=1500 pos=3000 neg=3000 stages=22 ship=22
    opts="--mode ALL $jitter --negatives-from-positives --part-negatives 0.4 --max-depth 2" refs="" ;;
  # Chairs are thin frames on a background that shows through: shifted crops cut the legs
  # off, so jitter in scale only a little. LBP features (Haar ALL on 20x30 took 5 minutes of
  # boosting a stage and stalled at 13), body negatives, a train set of 5000 positive images
  # at four a scene (3503 distinct chairs), 6000 positives and negatives a stage; 26 stages
  # cut from a 28-stage run, the depth of highest AP50 on the validation set
  # (training/configs/chair_val.yaml). Scored with scale factor 1.1 and 5 neighbours: of
  # scale factors 1.1 and 1.2 and 1-5 neighbours, the setting of highest recall on the
  # validation set whose share false there is at most the dissertation's (41.4 %).
  chair) count=5000 pos=6000 neg=6000 stages=28 ship=26
    opts="--feature-type LBP --jitter-copies 3 --jitter-shift 0.03 --jitter-scale 0.1 --mirror-positives --negatives-from-positives"
    detect="--scale-factor 1.1 --min-neighbors 5" refs="" ;;
  # Plants: 3:4 windows (15x20) on boxes that keep the plant's height, negatives from the
  # positive images too, windows on the plants themselves among them when their IoU with
  # the plant's box is below 0.4 (a crown without its trunk and pot), depth-2 trees, and a
  # per-stage hit rate of 0.998 (0.998^22 = 0.96 of the positives kept, 0.995^22 = 0.90);
  # a train set of 3000 positive images at four a scene (1807 distinct plants); 22 stages,
  # chosen on the validation set (training/configs/plant_val.yaml) as the depth of highest
  # recall whose share of false detections there is at most 9.3 %. Scored with scale factor
  # 1.1 and 5 neighbours, chosen on the validation set by the same rule (as for chairs).
  plant) count=3000 pos=3000 neg=3000 stages=22 ship=22
    opts="--mode ALL $jitter --negatives-from-positives --part-negatives 0.4 --max-depth 2 --min-hit-rate 0.998"
    detect="--scale-factor 1.1 --min-neighbors 5" refs="" ;;
  *) echo "reproduce.sh: unknown class '$cls'" >&2; exit 2 ;;
esac
gen() {  # config out [count]
  local resume=""
  [ -d "$2" ] && resume="--resume"
  "$bin" generate "$1" --out "$2" --seed 1 ${3:+--count $3} $resume
}
train() {  # run_dir stages: the class's training command (resumes; fewer stages cut)
  "$bin" train --data "$work/${data}_train" --class "$tcls" --out "$1" \
    --num-pos "$pos" --num-neg "$neg" --num-stages "$2" --seed 1 $opts
}
gen "training/configs/${cls}_train.yaml" "$work/${cls}_train" "$count"
[ "$data" = "$cls" ] || gen "training/configs/${data}_train.yaml" "$work/${data}_train" "$count"
rc=0
train "$work/${cls}_run" "$stages" || rc=$?
# Exit code 3: training stopped early for the cause it printed; its stages are kept.
[ "$rc" -eq 0 ] || [ "$rc" -eq 3 ] || exit "$rc"
[ "$rc" -eq 0 ] || echo "reproduce.sh: $cls: training stopped early; scoring its finished stages" >&2
run="$work/${cls}_run"
if [ "$ship" -lt "$stages" ]; then
  # Cut a copy of the finished run to the shipped depth (train with fewer stages cuts).
  rm -rf "${run}_$ship"
  cp -r "$run" "${run}_$ship"
  run="${run}_$ship"
  train "$run" "$ship"
fi
if [ "$mirror" = 0 ]; then
  cp "$run/cascade.xml" "training/models/${cls}.xml"
else
  "$bin" cascade mirror "$run/cascade.xml" "training/models/${cls}.xml"
fi
gen "training/configs/${eclass}_test.yaml" "$work/${eclass}_test"
"$bin" dataset stats "$work/${eclass}_test" --sheet "$work/${eclass}_test/contact_sheet.png" | sed -n 1,8p
cascades=(--cascade "training/models/${cls}.xml")
for r in $refs; do cascades+=(--cascade "$r"); done
"$bin" eval "${cascades[@]}" --data "$work/${eclass}_test" --class "$eclass" --out "training/models/${cls}" $detect
"$bin" eval --cascade "training/models/${cls}.xml" --data "$work/${eclass}_test" \
  --class "$eclass" --out "training/models/${cls}/robustness" $detect $robust

% Scenario rule file for video_only.yaml: witnessing comes from video only (perception_given):
% both see Sally's put; only Anne sees her own take and put.
perception_given.
saw(sally, put(sally, marble, basket), 0).
saw(anne, put(sally, marble, basket), 0).
saw(anne, take(anne, marble), 1).
saw(anne, put(anne, marble, box), 2).

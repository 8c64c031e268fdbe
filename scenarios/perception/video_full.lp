% Scenario rule file for video_only_control.yaml: witnessing from video only; both see everything.
perception_given.
saw(sally, put(sally, marble, basket), 0).
saw(anne, put(sally, marble, basket), 0).
saw(sally, take(anne, marble), 1).
saw(anne, take(anne, marble), 1).
saw(sally, put(anne, marble, box), 2).
saw(anne, put(anne, marble, box), 2).

#!/usr/bin/env python3
"""bag_recorder's splits: 40 messages of 100 kB on /chunks (4 MB) into 1 MB splits with at most 2 files: the
newest two remain (NAME_<k>.bag closed, NAME_<k+1>.bag.active still open), each closed one a readable bag of
consecutive messages, at most a message over 1 MB, the older splits deleted."""
import glob
import os
import time
import unittest

import rosbag
import rospy
import rostest
from std_msgs.msg import UInt8MultiArray


class BagRecorderTest(unittest.TestCase):
    def test_splits_keep_the_newest(self):
        bag = rospy.get_param("~bag")
        stem = bag[:-len(".bag")]
        for old in glob.glob(stem + "_*"):
            os.remove(old)
        pub = rospy.Publisher("/chunks", UInt8MultiArray, queue_size=100)
        deadline = time.monotonic() + 20.0
        while pub.get_num_connections() == 0 and time.monotonic() < deadline:
            time.sleep(0.05)
        self.assertEqual(pub.get_num_connections(), 1, "the recorder does not subscribe")
        for i in range(40):
            pub.publish(UInt8MultiArray(data=bytes([i]) * 100000))
            time.sleep(0.02)
        time.sleep(1.0)
        files = sorted(os.path.basename(f) for f in glob.glob(stem + "_*"))
        name = os.path.basename(stem)
        self.assertEqual(len(files), 2, files)
        closed = [f for f in files if f.endswith(".bag")]
        self.assertEqual(len(closed), 1, files)
        k = int(closed[0][len(name) + 1:-len(".bag")])
        self.assertGreaterEqual(k, 2, "older splits were deleted")
        self.assertEqual(files[1] if files[0] == closed[0] else files[0], "%s_%d.bag.active" % (name, k + 1))
        size = os.path.getsize(stem + "_%d.bag" % k)
        self.assertLess(size, 1024 * 1024 + 2 * 100000 + 20000)
        with rosbag.Bag(stem + "_%d.bag" % k) as b:
            firsts = [m.data[0] for _, m, _ in b.read_messages(topics=["/chunks"])]
        self.assertGreaterEqual(len(firsts), 9)
        self.assertEqual(firsts, list(range(firsts[0], firsts[0] + len(firsts))), "consecutive, none lost")
        for f in glob.glob(stem + "_*"):
            os.remove(f)


if __name__ == "__main__":
    rospy.init_node("test_bag_recorder")
    rostest.rosrun("tb3_fsr", "test_bag_recorder", BagRecorderTest)
